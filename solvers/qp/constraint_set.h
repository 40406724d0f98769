// The constraints of a QpProblem as the dual method sees them: every finite bound is one
// inequality  n'x >= b  with, for side s (-1 lower, +1 upper) of constraint c (a variable bound
// when c < n, row c - n otherwise, with coefficient vector a_c):
//   n = -s a_c,  b = -s bound_c,  violation = b - n'x = s (a_c'x - bound_c).
// A constraint with lower == upper is an equality (a free multiplier, never dropped).
// Build is incremental: bounds are re-read in O(n + m), but a live row's coefficients (and its
// nonzeros and norm) are re-copied only when they differ from the copy kept from the previous
// Build (an O(n) comparison), so a caller that switches a few rows between solves pays O(n) per
// changed row. Switched-off rows are skipped everywhere.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "solvers/qp/qp_problem.h"

namespace overtake::qp {

struct ConstraintRef {
  int index = 0;         // < n: bound on x(index); >= n: row index - n
  signed char side = 0;  // -1 lower, +1 upper

  friend bool operator==(ConstraintRef a, ConstraintRef b) { return a.index == b.index && a.side == b.side; }
};

struct Violation {
  ConstraintRef ref;
  double amount = 0.0;  // b - n'x > 0
  bool found = false;
};

// For MostViolated: both sides of constraint c (bounds lower, upper; activity a_c'x; inverse_norm
// 1/|a_c|): keeps in `worst` the largest violation / |a_c| among violations > primal_tolerance
// max(1, |bound|) (a zero row's by amount alone while nothing else is found).
void ConsiderSides(int c, double activity, double lower, double upper, double inverse_norm, double primal_tolerance,
                   Violation& worst, double& worst_scaled);

class ConstraintSet {
 public:
  // Brings the copy up to date with `problem`; returns false (and names the constraint in *why)
  // if some lower > upper.
  bool Build(const QpProblem& problem, std::string* why);

  int num_variables() const { return n_; }
  bool IsEquality(int c) const { return lower_[c] == upper_[c]; }
  bool HasSide(ConstraintRef ref) const;  // the bound on that side is finite (and the row is live)
  double Bound(ConstraintRef ref) const { return ref.side < 0 ? lower_[ref.index] : upper_[ref.index]; }
  double Activity(int c, const Eigen::VectorXd& x) const { return c < n_ ? x(c) : RowDot(c - n_, x); }
  // b of the inequality n'x >= b.
  double Rhs(ConstraintRef ref) const { return -ref.side * Bound(ref); }
  // Identifies the coefficients of constraint c: 0 for a variable bound (its normal is a unit
  // vector), for a row a stamp that is new each time Build re-copies the row. Equal stamps mean
  // bitwise equal normals.
  std::uint64_t NormalStamp(int c) const { return c < n_ ? 0 : row_stamp_[c - n_]; }
  // d = J'n for the normal n of `ref` (O(n) for a bound, O(n^2) for a row).
  void ProjectNormal(ConstraintRef ref, const Eigen::MatrixXd& J, Eigen::VectorXd& d) const;
  // The most violated inequality (violation / |a_c|, over violations > primal_tolerance * max(1, |b|)).
  Violation MostViolated(const Eigen::VectorXd& x, double primal_tolerance) const;

  const std::vector<int>& equalities() const { return equalities_; }

 private:
  // Resizes every per-constraint array and forgets the row copies (a new shape).
  void Reshape(int n, int m);
  // rows_(r, :) = problem.A(r, :) with its nonzeros, norm and a new stamp, unless already equal.
  void UpdateRow(const QpProblem& problem, int r);
  // a_r'x through the nonzeros when the row is sparse (rate rows have two), densely otherwise.
  double RowDot(int r, const Eigen::VectorXd& x) const;
  bool IsSparse(int r) const { return 4 * nonzero_count_[r] < n_; }
  void Consider(int c, double activity, double primal_tolerance, Violation& worst, double& worst_scaled) const {
    ConsiderSides(c, activity, lower_[c], upper_[c], inverse_norm_[c], primal_tolerance, worst, worst_scaled);
  }

  int n_ = -1;
  int m_ = -1;
  std::vector<double> lower_, upper_;  // per constraint c, variable bounds then rows
  std::vector<double> inverse_norm_;   // 1 / |a_c| (0 for a zero row)
  std::vector<int> live_rows_;         // rows (0-based) with a finite bound
  std::vector<int> equalities_;        // constraints c with lower == upper
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows_;  // copies of the rows of A
  std::vector<bool> row_copied_;       // rows_(r, :) holds a copy of some A(r, :) (with its nonzeros)
  std::vector<std::uint64_t> row_stamp_;
  std::uint64_t next_stamp_ = 1;
  // Nonzeros of row r at offsets r n .. r n + nonzero_count_[r] - 1.
  std::vector<int> nonzero_count_, nonzero_col_;
  std::vector<double> nonzero_value_;
};

}  // namespace overtake::qp
