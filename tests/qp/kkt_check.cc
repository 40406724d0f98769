#include "tests/qp/kkt_check.h"

#include <algorithm>
#include <cmath>

namespace overtake::qp::testing {
namespace {

// One constraint lower <= activity <= upper with multiplier y (y > 0 pushes against upper).
void CheckOne(double lower, double upper, double activity, double y, double dual_scale, KktErrors& e) {
  if (std::isfinite(lower)) e.primal = std::max(e.primal, (lower - activity) / std::max(1.0, std::abs(lower)));
  if (std::isfinite(upper)) e.primal = std::max(e.primal, (activity - upper) / std::max(1.0, std::abs(upper)));
  if (y > 0.0) {
    if (!std::isfinite(upper)) e.dual_sign = std::max(e.dual_sign, y / dual_scale);
    else e.complementarity = std::max(e.complementarity, y * std::abs(upper - activity) / dual_scale);
  } else if (y < 0.0) {
    if (!std::isfinite(lower)) e.dual_sign = std::max(e.dual_sign, -y / dual_scale);
    else e.complementarity = std::max(e.complementarity, -y * std::abs(activity - lower) / dual_scale);
  }
}

}  // namespace

double KktErrors::Max() const { return std::max({primal, stationarity, complementarity, dual_sign}); }

KktErrors CheckKkt(const QpProblem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& y,
                   const Eigen::VectorXd& w) {
  KktErrors e;
  const double dual_scale = std::max(1.0, p.q.lpNorm<Eigen::Infinity>());
  const Eigen::VectorXd activity = p.A * x;
  for (int j = 0; j < p.num_variables(); ++j) CheckOne(p.lower(j), p.upper(j), x(j), w(j), dual_scale, e);
  for (int r = 0; r < p.num_rows(); ++r) CheckOne(p.row_lower(r), p.row_upper(r), activity(r), y(r), dual_scale, e);
  const Eigen::VectorXd gradient = p.P * x + p.q + p.A.transpose() * y + w;
  e.stationarity = gradient.lpNorm<Eigen::Infinity>() / dual_scale;
  return e;
}

}  // namespace overtake::qp::testing
