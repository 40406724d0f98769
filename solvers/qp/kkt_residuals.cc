#include "solvers/qp/kkt_residuals.h"

#include <algorithm>

namespace overtake::qp {

double PrimalResidual(const QpProblem& problem, const Eigen::VectorXd& x) {
  double worst = 0.0;
  for (int j = 0; j < problem.num_variables(); ++j) {
    worst = std::max({worst, problem.lower(j) - x(j), x(j) - problem.upper(j)});
  }
  for (int r = 0; r < problem.num_rows(); ++r) {
    if (IsSwitchedOff(problem.row_lower(r), problem.row_upper(r))) continue;
    const double activity = problem.A.row(r).dot(x);
    worst = std::max({worst, problem.row_lower(r) - activity, activity - problem.row_upper(r)});
  }
  return worst;
}

double DualResidual(const QpProblem& problem, const Eigen::VectorXd& x, const Eigen::VectorXd& row_duals,
                    const Eigen::VectorXd& bound_duals, Eigen::VectorXd& gradient) {
  gradient.noalias() = problem.P * x;
  gradient += problem.q + bound_duals;
  for (int r = 0; r < problem.num_rows(); ++r) {
    if (row_duals(r) != 0.0) gradient += row_duals(r) * problem.A.row(r).transpose();
  }
  return gradient.lpNorm<Eigen::Infinity>();
}

}  // namespace overtake::qp
