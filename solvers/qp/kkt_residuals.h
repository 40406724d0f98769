// KKT residuals of a QpProblem at (x, y, w):
//   primal: max over finite bounds of the violation of lower <= x <= upper and row_lower <= Ax <= row_upper;
//   dual:   |P x + q + A'y + w|_inf  (stationarity; signs and complementarity are the solver's invariants).
#pragma once

#include <Eigen/Core>

#include "solvers/qp/qp_problem.h"

namespace overtake::qp {

double PrimalResidual(const QpProblem& problem, const Eigen::VectorXd& x);

// `gradient` is a caller-owned n-vector workspace (no allocation when sized).
double DualResidual(const QpProblem& problem, const Eigen::VectorXd& x, const Eigen::VectorXd& row_duals,
                    const Eigen::VectorXd& bound_duals, Eigen::VectorXd& gradient);

}  // namespace overtake::qp
