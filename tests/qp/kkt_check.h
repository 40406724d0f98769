// KKT conditions of a QpProblem at (x, y, w), checked independently of the solver's own report.
// Convention: P x + q + A'y + w = 0, y_r >= 0 only at row_upper, y_r <= 0 only at row_lower (w alike).
#pragma once

#include <Eigen/Core>

#include "solvers/qp/qp_problem.h"

namespace overtake::qp::testing {

struct KktErrors {
  double primal = 0.0;           // max violation / max(1, |bound|)
  double stationarity = 0.0;     // |Px + q + A'y + w|_inf / max(1, |q|_inf)
  double complementarity = 0.0;  // max |multiplier| * slack of the side it pushes against, / max(1, |q|_inf)
  double dual_sign = 0.0;        // max multiplier of the wrong sign (or on an absent bound), / max(1, |q|_inf)
  double Max() const;
};

KktErrors CheckKkt(const QpProblem& problem, const Eigen::VectorXd& x, const Eigen::VectorXd& row_duals,
                   const Eigen::VectorXd& bound_duals);

}  // namespace overtake::qp::testing
