#include "solvers/qp/sparse_qp_problem.h"

#include <algorithm>
#include <cmath>

namespace overtake::qp {

bool SparseQpProblem::IsWellFormed(std::string* why) const {
  const int n = num_variables();
  const int m = num_rows();
  if (row_lower.size() != m || row_upper.size() != m) return *why = "row bounds must have one entry per row", false;
  if (lower.size() != n || upper.size() != n) return *why = "variable bounds must have n entries", false;
  if (!q.allFinite()) return *why = "q must be finite", false;
  if (proximal_weights.size() != 0 && (proximal_weights.size() != n || !(proximal_weights.array() >= 0.0).all()))
    return *why = "proximal_weights must be empty or n values >= 0", false;
  for (const formulation::SparseEntry& e : hessian) {
    if (e.row < 0 || e.col < e.row || e.col >= n) return *why = "P entries must be in the upper triangle", false;
    if (!std::isfinite(e.value)) return *why = "P must be finite", false;
  }
  for (const std::vector<RowTerm>& row : rows)
    for (const RowTerm& t : row) {
      if (t.col < 0 || t.col >= n) return *why = "a row term's column is out of range", false;
      if (!std::isfinite(t.value)) return *why = "A must be finite", false;
    }
  if (row_lower.hasNaN() || row_upper.hasNaN() || lower.hasNaN() || upper.hasNaN()) return *why = "NaN bound", false;
  return true;
}

void SparseQpProblem::MultiplyHessian(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  y.setZero(x.size());
  for (const formulation::SparseEntry& e : hessian) {
    y(e.row) += e.value * x(e.col);
    if (e.row != e.col) y(e.col) += e.value * x(e.row);
  }
}

double SparseQpProblem::RowDot(int r, const Eigen::VectorXd& x) const {
  double sum = 0.0;
  for (const RowTerm& t : rows[r]) sum += t.value * x(t.col);
  return sum;
}

double SparseQpProblem::Objective(const Eigen::VectorXd& x) const {
  double value = q.dot(x);
  for (const formulation::SparseEntry& e : hessian) {
    const double term = e.value * x(e.row) * x(e.col);
    value += e.row == e.col ? 0.5 * term : term;
  }
  return value;
}

double SparseQpProblem::MaxDiagonal() const {
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(num_variables());
  for (const formulation::SparseEntry& e : hessian)
    if (e.row == e.col) diagonal(e.row) += e.value;
  return diagonal.size() > 0 ? std::max(0.0, diagonal.maxCoeff()) : 0.0;
}

SparseQpProblem SparseFromTriplets(const formulation::SparseQp& sparse) {
  const int n = sparse.num_variables;
  const int m = sparse.num_rows;
  SparseQpProblem out;
  out.hessian = sparse.hessian;
  out.q = Eigen::Map<const Eigen::VectorXd>(sparse.linear.data(), n);
  out.rows.assign(m, {});
  for (const formulation::SparseEntry& e : sparse.rows) {
    std::vector<RowTerm>& row = out.rows[e.row];
    auto it = std::find_if(row.begin(), row.end(), [&](const RowTerm& t) { return t.col == e.col; });
    if (it != row.end()) it->value += e.value;
    else row.push_back({e.col, e.value});
  }
  out.row_lower = Eigen::Map<const Eigen::VectorXd>(sparse.row_lower.data(), m);
  out.row_upper = Eigen::Map<const Eigen::VectorXd>(sparse.row_upper.data(), m);
  out.lower = Eigen::Map<const Eigen::VectorXd>(sparse.lower.data(), n);
  out.upper = Eigen::Map<const Eigen::VectorXd>(sparse.upper.data(), n);
  return out;
}

QpProblem DenseCopy(const SparseQpProblem& problem) {
  const int n = problem.num_variables();
  const int m = problem.num_rows();
  QpProblem dense;
  dense.P = Eigen::MatrixXd::Zero(n, n);
  for (const formulation::SparseEntry& e : problem.hessian) {
    dense.P(e.row, e.col) += e.value;
    if (e.row != e.col) dense.P(e.col, e.row) += e.value;
  }
  dense.q = problem.q;
  dense.A = Eigen::MatrixXd::Zero(m, n);
  for (int r = 0; r < m; ++r)
    for (const RowTerm& t : problem.rows[r]) dense.A(r, t.col) += t.value;
  dense.row_lower = problem.row_lower;
  dense.row_upper = problem.row_upper;
  dense.lower = problem.lower;
  dense.upper = problem.upper;
  return dense;
}

}  // namespace overtake::qp
