#include "solvers/qp/sparse_constraint_set.h"

#include <cmath>

namespace overtake::qp {

bool SparseConstraintSet::Build(const SparseQpProblem& problem, std::string* why) {
  problem_ = &problem;
  const int n = problem.num_variables();
  const int m = problem.num_rows();
  if (n != n_ || static_cast<int>(unit_.size()) != n) {
    unit_.resize(n);
    for (int j = 0; j < n; ++j) unit_[j] = {{j, 1.0}};
  }
  n_ = n;
  lower_.resize(n + m);
  upper_.resize(n + m);
  inverse_norm_.assign(n + m, 1.0);
  live_rows_.clear();
  equalities_.clear();
  for (int c = 0; c < n + m; ++c) {
    const bool is_row = c >= n;
    lower_[c] = is_row ? problem.row_lower(c - n) : problem.lower(c);
    upper_[c] = is_row ? problem.row_upper(c - n) : problem.upper(c);
    if (lower_[c] > upper_[c] || lower_[c] == kInfinity || upper_[c] == -kInfinity) {
      *why = (is_row ? "row " + std::to_string(c - n) : "variable " + std::to_string(c)) +
             " has lower bound > upper bound";
      return false;
    }
    if (is_row) {
      if (IsSwitchedOff(lower_[c], upper_[c])) continue;
      double squared = 0.0;
      for (const RowTerm& t : problem.rows[c - n]) squared += t.value * t.value;
      inverse_norm_[c] = squared > 0.0 ? 1.0 / std::sqrt(squared) : 0.0;
      live_rows_.push_back(c - n);
    }
    if (IsEquality(c)) equalities_.push_back(c);
  }
  return true;
}

bool SparseConstraintSet::HasSide(ConstraintRef ref) const {
  if (ref.index < 0 || ref.index >= num_constraints()) return false;
  if (ref.index >= n_ && IsSwitchedOff(lower_[ref.index], upper_[ref.index])) return false;
  return std::isfinite(Bound(ref));
}

void SparseConstraintSet::AddNormal(ConstraintRef ref, double scale, Eigen::VectorXd& y) const {
  const double s = -ref.side * scale;
  for (const RowTerm& t : Terms(ref.index)) y(t.col) += s * t.value;
}

Violation SparseConstraintSet::MostViolated(const Eigen::VectorXd& x, double primal_tolerance) const {
  Violation worst;
  double worst_scaled = 0.0;
  for (int j = 0; j < n_; ++j) {
    if (!IsEquality(j)) Consider(j, x(j), primal_tolerance, worst, worst_scaled);
  }
  for (const int r : live_rows_) {
    if (!IsEquality(n_ + r)) Consider(n_ + r, problem_->RowDot(r, x), primal_tolerance, worst, worst_scaled);
  }
  return worst;
}

}  // namespace overtake::qp
