// The constraints of a QpProblem as the dual method sees them: every finite bound is one
// inequality  n'x >= b  with, for side s (-1 lower, +1 upper) of constraint c (a variable bound
// when c < n, row c - n otherwise, with coefficient vector a_c):
//   n = -s a_c,  b = -s bound_c,  violation = b - n'x = s (a_c'x - bound_c).
// A constraint with lower == upper is an equality (a free multiplier, never dropped).
// Built once per Solve in O(m n); switched-off rows are skipped everywhere after that.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "solvers/qp/qp_problem.h"

namespace overtake::qp {

struct ConstraintRef {
  int index = 0;         // < n: bound on x(index); >= n: row index - n
  signed char side = 0;  // -1 lower, +1 upper
};

struct Violation {
  ConstraintRef ref;
  double amount = 0.0;  // b - n'x > 0
  bool found = false;
};

class ConstraintSet {
 public:
  // Copies the live rows; returns false (and names the constraint in *why) if some lower > upper.
  bool Build(const QpProblem& problem, std::string* why);

  int num_variables() const { return n_; }
  bool IsEquality(int c) const { return lower_[c] == upper_[c]; }
  bool HasSide(ConstraintRef ref) const;  // the bound on that side is finite (and the row is live)
  double Bound(ConstraintRef ref) const { return ref.side < 0 ? lower_[ref.index] : upper_[ref.index]; }
  double Activity(int c, const Eigen::VectorXd& x) const { return c < n_ ? x(c) : RowDot(c - n_, x); }
  // b of the inequality n'x >= b.
  double Rhs(ConstraintRef ref) const { return -ref.side * Bound(ref); }
  // d = J'n for the normal n of `ref` (O(n) for a bound, O(n^2) for a row).
  void ProjectNormal(ConstraintRef ref, const Eigen::MatrixXd& J, Eigen::VectorXd& d) const;
  // The most violated inequality (violation / |a_c|, over violations > primal_tolerance * max(1, |b|)).
  Violation MostViolated(const Eigen::VectorXd& x, double primal_tolerance) const;

  const std::vector<int>& equalities() const { return equalities_; }

 private:
  // a_r'x through the nonzeros when the row is sparse (rate rows have two), densely otherwise.
  double RowDot(int r, const Eigen::VectorXd& x) const;
  bool IsSparse(int r) const { return 4 * (row_start_[r + 1] - row_start_[r]) < n_; }

  int n_ = 0;
  std::vector<double> lower_, upper_;  // per constraint c, variable bounds then rows
  std::vector<double> inverse_norm_;   // 1 / |a_c| (0 for a zero row)
  std::vector<int> live_rows_;         // rows (0-based) with a finite bound
  std::vector<int> equalities_;        // constraints c with lower == upper
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows_;  // A, live rows filled
  // Nonzeros of the live rows (compressed rows; a switched-off row has none).
  std::vector<int> row_start_, nonzero_col_;
  std::vector<double> nonzero_value_;
};

}  // namespace overtake::qp
