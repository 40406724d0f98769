#include "solvers/qp/constraint_set.h"

#include <cmath>
#include <string>

namespace overtake::qp {

bool ConstraintSet::Build(const QpProblem& problem, std::string* why) {
  n_ = problem.num_variables();
  const int m = problem.num_rows();
  lower_.resize(n_ + m);
  upper_.resize(n_ + m);
  inverse_norm_.resize(n_ + m);
  live_rows_.clear();
  equalities_.clear();
  row_start_.assign(m + 1, 0);
  nonzero_col_.clear();
  nonzero_value_.clear();
  if (rows_.rows() < m || rows_.cols() != n_) rows_.resize(std::max<Eigen::Index>(m, rows_.rows()), n_);
  for (int c = 0; c < n_ + m; ++c) {
    const bool is_row = c >= n_;
    lower_[c] = is_row ? problem.row_lower(c - n_) : problem.lower(c);
    upper_[c] = is_row ? problem.row_upper(c - n_) : problem.upper(c);
    if (lower_[c] > upper_[c] || lower_[c] == kInfinity || upper_[c] == -kInfinity) {
      *why = (is_row ? "row " + std::to_string(c - n_) : "variable " + std::to_string(c)) +
             " has lower bound > upper bound";
      return false;
    }
    if (is_row) row_start_[c - n_ + 1] = row_start_[c - n_];
    if (is_row && IsSwitchedOff(lower_[c], upper_[c])) continue;
    if (is_row) {
      rows_.row(c - n_) = problem.A.row(c - n_);
      for (int j = 0; j < n_; ++j) {
        if (rows_(c - n_, j) == 0.0) continue;
        nonzero_col_.push_back(j);
        nonzero_value_.push_back(rows_(c - n_, j));
        ++row_start_[c - n_ + 1];
      }
      const double norm = rows_.row(c - n_).norm();
      inverse_norm_[c] = norm > 0.0 ? 1.0 / norm : 0.0;
      live_rows_.push_back(c - n_);
    } else {
      inverse_norm_[c] = 1.0;
    }
    if (IsEquality(c)) equalities_.push_back(c);
  }
  return true;
}

bool ConstraintSet::HasSide(ConstraintRef ref) const {
  if (ref.index < 0 || ref.index >= static_cast<int>(lower_.size())) return false;
  if (ref.index >= n_ && IsSwitchedOff(lower_[ref.index], upper_[ref.index])) return false;
  return std::isfinite(Bound(ref));
}

void ConstraintSet::ProjectNormal(ConstraintRef ref, const Eigen::MatrixXd& J, Eigen::VectorXd& d) const {
  if (ref.index < n_) {
    d = J.row(ref.index).transpose();
  } else if (const int r = ref.index - n_; IsSparse(r)) {
    d.setZero();
    for (int k = row_start_[r]; k < row_start_[r + 1]; ++k) d += nonzero_value_[k] * J.row(nonzero_col_[k]).transpose();
  } else {
    d.noalias() = J.transpose() * rows_.row(r).transpose();
  }
  if (ref.side > 0) d = -d;
}

Violation ConstraintSet::MostViolated(const Eigen::VectorXd& x, double primal_tolerance) const {
  Violation worst;
  double worst_scaled = 0.0;
  auto consider = [&](int c, double activity) {
    for (const signed char side : {static_cast<signed char>(-1), static_cast<signed char>(1)}) {
      const double bound = side < 0 ? lower_[c] : upper_[c];
      if (!std::isfinite(bound)) continue;
      const double amount = side * (activity - bound);
      if (amount <= primal_tolerance * std::max(1.0, std::abs(bound))) continue;
      const double scaled = amount * inverse_norm_[c];
      if (scaled > worst_scaled || (!worst.found && amount > 0.0)) {
        worst_scaled = scaled;
        worst = {{c, side}, amount, true};
      }
    }
  };
  for (int j = 0; j < n_; ++j) {
    if (!IsEquality(j)) consider(j, x(j));
  }
  for (const int r : live_rows_) {
    if (!IsEquality(n_ + r)) consider(n_ + r, RowDot(r, x));
  }
  return worst;
}

double ConstraintSet::RowDot(int r, const Eigen::VectorXd& x) const {
  if (!IsSparse(r)) return rows_.row(r).dot(x);
  double sum = 0.0;
  for (int k = row_start_[r]; k < row_start_[r + 1]; ++k) sum += nonzero_value_[k] * x(nonzero_col_[k]);
  return sum;
}

}  // namespace overtake::qp
