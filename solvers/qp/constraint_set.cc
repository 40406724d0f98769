#include "solvers/qp/constraint_set.h"

#include <cmath>
#include <string>

namespace overtake::qp {
namespace {

// a(j) == b(j) for every j, compared as doubles (so a copied row equals its source).
template <typename RowA, typename RowB>
bool SameCoefficients(const RowA& a, const RowB& b) {
  for (Eigen::Index j = 0; j < a.size(); ++j) {
    if (a(j) != b(j)) return false;
  }
  return true;
}

}  // namespace

void ConstraintSet::Reshape(int n, int m) {
  n_ = n;
  m_ = m;
  lower_.assign(n + m, 0.0);
  upper_.assign(n + m, 0.0);
  inverse_norm_.assign(n + m, 1.0);
  rows_.resize(m, n);
  row_copied_.assign(m, false);
  row_stamp_.assign(m, 0);
  nonzero_count_.assign(m, 0);
  nonzero_col_.assign(static_cast<std::size_t>(m) * n, 0);
  nonzero_value_.assign(static_cast<std::size_t>(m) * n, 0.0);
  live_rows_.reserve(m);
  equalities_.reserve(n + m);
}

void ConstraintSet::UpdateRow(const QpProblem& problem, int r) {
  if (row_copied_[r] && SameCoefficients(rows_.row(r), problem.A.row(r))) return;
  rows_.row(r) = problem.A.row(r);
  int count = 0;
  const std::size_t offset = static_cast<std::size_t>(r) * n_;
  for (int j = 0; j < n_; ++j) {
    if (rows_(r, j) == 0.0) continue;
    nonzero_col_[offset + count] = j;
    nonzero_value_[offset + count] = rows_(r, j);
    ++count;
  }
  nonzero_count_[r] = count;
  const double norm = rows_.row(r).norm();
  inverse_norm_[n_ + r] = norm > 0.0 ? 1.0 / norm : 0.0;
  row_copied_[r] = true;
  row_stamp_[r] = next_stamp_++;
}

bool ConstraintSet::Build(const QpProblem& problem, std::string* why) {
  const int n = problem.num_variables();
  const int m = problem.num_rows();
  if (n != n_ || m != m_) Reshape(n, m);
  live_rows_.clear();
  equalities_.clear();
  for (int c = 0; c < n_ + m_; ++c) {
    const bool is_row = c >= n_;
    lower_[c] = is_row ? problem.row_lower(c - n_) : problem.lower(c);
    upper_[c] = is_row ? problem.row_upper(c - n_) : problem.upper(c);
    if (lower_[c] > upper_[c] || lower_[c] == kInfinity || upper_[c] == -kInfinity) {
      *why = (is_row ? "row " + std::to_string(c - n_) : "variable " + std::to_string(c)) +
             " has lower bound > upper bound";
      return false;
    }
    if (is_row) {
      if (IsSwitchedOff(lower_[c], upper_[c])) continue;
      UpdateRow(problem, c - n_);
      live_rows_.push_back(c - n_);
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
    const std::size_t offset = static_cast<std::size_t>(r) * n_;
    for (int k = 0; k < nonzero_count_[r]; ++k) {
      d += nonzero_value_[offset + k] * J.row(nonzero_col_[offset + k]).transpose();
    }
  } else {
    d.noalias() = J.transpose() * rows_.row(r).transpose();
  }
  if (ref.side > 0) d = -d;
}

void ConsiderSides(int c, double activity, double lower, double upper, double inverse_norm, double primal_tolerance,
                   Violation& worst, double& worst_scaled) {
  for (const signed char side : {static_cast<signed char>(-1), static_cast<signed char>(1)}) {
    const double bound = side < 0 ? lower : upper;
    if (!std::isfinite(bound)) continue;
    const double amount = side * (activity - bound);
    if (amount <= primal_tolerance * std::max(1.0, std::abs(bound))) continue;
    const double scaled = amount * inverse_norm;
    if (scaled > worst_scaled || (!worst.found && amount > 0.0)) {
      worst_scaled = scaled;
      worst = {{c, side}, amount, true};
    }
  }
}

Violation ConstraintSet::MostViolated(const Eigen::VectorXd& x, double primal_tolerance) const {
  Violation worst;
  double worst_scaled = 0.0;
  for (int j = 0; j < n_; ++j) {
    if (!IsEquality(j)) Consider(j, x(j), primal_tolerance, worst, worst_scaled);
  }
  for (const int r : live_rows_) {
    if (!IsEquality(n_ + r)) Consider(n_ + r, RowDot(r, x), primal_tolerance, worst, worst_scaled);
  }
  return worst;
}

double ConstraintSet::RowDot(int r, const Eigen::VectorXd& x) const {
  if (!IsSparse(r)) return rows_.row(r).dot(x);
  double sum = 0.0;
  const std::size_t offset = static_cast<std::size_t>(r) * n_;
  for (int k = 0; k < nonzero_count_[r]; ++k) sum += nonzero_value_[offset + k] * x(nonzero_col_[offset + k]);
  return sum;
}

}  // namespace overtake::qp
