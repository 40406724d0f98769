// The constraints of a SparseQpProblem as the dual method sees them, with the conventions of
// constraint_set.h: every finite bound of constraint c (a variable bound when c < n, row c - n
// otherwise, coefficients a_c) is one inequality n'x >= b, for side s (-1 lower, +1 upper):
//   n = -s a_c,  b = -s bound_c,  violation = s (a_c'x - bound_c);
// lower == upper is an equality (free multiplier, never dropped). Every operation costs the
// constraint's nonzeros (1 for a bound), so a scan for the most violated one is O(n + nnz(A)).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "solvers/qp/constraint_set.h"
#include "solvers/qp/sparse_qp_problem.h"

namespace overtake::qp {

class SparseConstraintSet {
 public:
  // Reads the bounds and points at `problem`'s rows (which must outlive the next Build); false
  // (and the constraint named in *why) if some lower > upper.
  bool Build(const SparseQpProblem& problem, std::string* why);

  int num_variables() const { return n_; }
  int num_constraints() const { return static_cast<int>(lower_.size()); }
  bool IsEquality(int c) const { return lower_[c] == upper_[c]; }
  bool HasSide(ConstraintRef ref) const;
  double Bound(ConstraintRef ref) const { return ref.side < 0 ? lower_[ref.index] : upper_[ref.index]; }
  double Rhs(ConstraintRef ref) const { return -ref.side * Bound(ref); }
  double Activity(int c, const Eigen::VectorXd& x) const { return c < n_ ? x(c) : problem_->RowDot(c - n_, x); }
  // n'x for the normal n of `ref`.
  double NormalDot(ConstraintRef ref, const Eigen::VectorXd& x) const { return -ref.side * Activity(ref.index, x); }
  // y += scale n.
  void AddNormal(ConstraintRef ref, double scale, Eigen::VectorXd& y) const;
  // The terms (col, coefficient of a_c) of constraint c; a bound is the single term (c, 1).
  const std::vector<RowTerm>& Terms(int c) const { return c < n_ ? unit_[c] : problem_->rows[c - n_]; }
  // The most violated inequality (violation / |a_c|, over violations > primal_tolerance * max(1, |b|)).
  Violation MostViolated(const Eigen::VectorXd& x, double primal_tolerance) const;

  const std::vector<int>& equalities() const { return equalities_; }
  const std::vector<int>& live_rows() const { return live_rows_; }

 private:
  void Consider(int c, double activity, double primal_tolerance, Violation& worst, double& worst_scaled) const {
    ConsiderSides(c, activity, lower_[c], upper_[c], inverse_norm_[c], primal_tolerance, worst, worst_scaled);
  }

  const SparseQpProblem* problem_ = nullptr;
  int n_ = 0;
  std::vector<double> lower_, upper_;  // per constraint c, variable bounds then rows
  std::vector<double> inverse_norm_;   // 1 / |a_c| (0 for a zero row: never the most violated by scale)
  std::vector<std::vector<RowTerm>> unit_;  // the term list of each variable bound
  std::vector<int> live_rows_;              // rows (0-based) with a finite bound
  std::vector<int> equalities_;             // constraints c with lower == upper
};

}  // namespace overtake::qp
