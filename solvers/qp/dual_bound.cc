#include "solvers/qp/dual_bound.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace overtake::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool AllFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
}

}  // namespace

std::optional<double> DualBound(const formulation::SparseQp& qp, const std::vector<double>& row_duals,
                                const std::vector<double>& bound_duals) {
  const int n = qp.num_variables;
  const int m = qp.num_rows;
  if (static_cast<int>(row_duals.size()) != m || static_cast<int>(bound_duals.size()) != n ||
      !AllFinite(row_duals) || !AllFinite(bound_duals))
    return std::nullopt;
  // L(x) = 1/2 x'Px + r'x + constant, r = q + A'y (+ w on the quadratic variables).
  double constant = qp.constant;
  Eigen::VectorXd r = Eigen::Map<const Eigen::VectorXd>(qp.linear.data(), n);
  for (int i = 0; i < m; ++i) {
    double y = row_duals[i];
    // y > 0 multiplies a'x - upper <= 0, y < 0 multiplies a'x - lower >= 0; clip to a finite side.
    if (y > 0.0 && !std::isfinite(qp.row_upper[i])) y = 0.0;
    if (y < 0.0 && !std::isfinite(qp.row_lower[i])) y = 0.0;
    if (y == 0.0) continue;
    constant -= y * (y > 0.0 ? qp.row_upper[i] : qp.row_lower[i]);
    for (const auto& e : qp.rows)
      if (e.row == i) r(e.col) += y * e.value;
  }
  std::vector<int> position(n, -1);  // index among the quadratic variables
  std::vector<int> quadratic;
  for (const auto& e : qp.hessian)
    for (int c : {e.row, e.col})
      if (position[c] < 0 && e.value != 0.0) {
        position[c] = static_cast<int>(quadratic.size());
        quadratic.push_back(c);
      }
  double bound = constant;
  for (int j = 0; j < n; ++j) {
    if (position[j] >= 0) {
      double w = bound_duals[j];
      if (w > 0.0 && !std::isfinite(qp.upper[j])) w = 0.0;
      if (w < 0.0 && !std::isfinite(qp.lower[j])) w = 0.0;
      r(j) += w;
      if (w != 0.0) bound -= w * (w > 0.0 ? qp.upper[j] : qp.lower[j]);
      continue;
    }
    // Linear variable: min of r_j x_j over [lower_j, upper_j].
    if (r(j) > 0.0) bound += std::isfinite(qp.lower[j]) ? r(j) * qp.lower[j] : -kInf;
    else if (r(j) < 0.0) bound += std::isfinite(qp.upper[j]) ? r(j) * qp.upper[j] : -kInf;
  }
  if (!quadratic.empty()) {
    const int k = static_cast<int>(quadratic.size());
    Eigen::MatrixXd pqq = Eigen::MatrixXd::Zero(k, k);
    for (const auto& e : qp.hessian) {
      if (position[e.row] < 0 || position[e.col] < 0) continue;
      const int a = position[e.row], b = position[e.col];
      pqq(a, b) += e.value;
      if (a != b) pqq(b, a) += e.value;
    }
    Eigen::VectorXd rq(k);
    for (int a = 0; a < k; ++a) rq(a) = r(quadratic[a]);
    const Eigen::LLT<Eigen::MatrixXd> llt(pqq);
    if (llt.info() != Eigen::Success) return std::nullopt;
    bound -= 0.5 * rq.dot(llt.solve(rq));  // min of 1/2 x'Px + r'x over R^k
  }
  if (!std::isfinite(bound)) return std::nullopt;
  return bound;
}

}  // namespace overtake::qp
