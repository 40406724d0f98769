#include "solvers/qp/qp_problem.h"

#include <cmath>

namespace overtake::qp {
namespace {

bool HasNaN(const Eigen::VectorXd& v) { return v.hasNaN(); }

// Every entry finite: x * 0 is 0 for finite x and NaN for ±inf and NaN, so the sum is NaN iff some
// entry is not finite (one vectorized pass, unlike Eigen's allFinite which forms x - x first).
bool AllFinite(const Eigen::MatrixXd& m) { return !std::isnan((m.array() * 0.0).sum()); }
bool AllFinite(const Eigen::VectorXd& v) { return !std::isnan((v.array() * 0.0).sum()); }

}  // namespace

bool QpProblem::IsWellFormed(std::string* why) const {
  const Eigen::Index n = q.size();
  const Eigen::Index m = A.rows();
  if (P.rows() != n || P.cols() != n) return *why = "P must be n x n with n = q.size()", false;
  if (A.cols() != n && m > 0) return *why = "A must have n columns", false;
  if (row_lower.size() != m || row_upper.size() != m) return *why = "row bounds must have A.rows() entries", false;
  if (lower.size() != n || upper.size() != n) return *why = "variable bounds must have n entries", false;
  if (!AllFinite(P) || !AllFinite(q) || !AllFinite(A)) return *why = "P, q and A must be finite", false;
  if (HasNaN(row_lower) || HasNaN(row_upper) || HasNaN(lower) || HasNaN(upper)) return *why = "NaN bound", false;
  return true;
}

double QpProblem::Objective(const Eigen::VectorXd& x) const { return 0.5 * x.dot(P * x) + q.dot(x); }

QpProblem FromSparse(const formulation::SparseQp& sparse) {
  const int n = sparse.num_variables;
  const int m = sparse.num_rows;
  QpProblem dense;
  dense.P = Eigen::MatrixXd::Zero(n, n);
  for (const auto& e : sparse.hessian) {
    dense.P(e.row, e.col) += e.value;
    if (e.row != e.col) dense.P(e.col, e.row) += e.value;
  }
  dense.q = Eigen::Map<const Eigen::VectorXd>(sparse.linear.data(), n);
  dense.A = Eigen::MatrixXd::Zero(m, n);
  for (const auto& e : sparse.rows) dense.A(e.row, e.col) += e.value;
  dense.row_lower = Eigen::Map<const Eigen::VectorXd>(sparse.row_lower.data(), m);
  dense.row_upper = Eigen::Map<const Eigen::VectorXd>(sparse.row_upper.data(), m);
  dense.lower = Eigen::Map<const Eigen::VectorXd>(sparse.lower.data(), n);
  dense.upper = Eigen::Map<const Eigen::VectorXd>(sparse.upper.data(), n);
  return dense;
}

}  // namespace overtake::qp
