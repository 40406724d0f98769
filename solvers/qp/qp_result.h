// Status, working set and result of a QP solve.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace overtake::qp {

enum class QpStatus {
  kOptimal,         // KKT point found: x optimal within the tolerances
  kInfeasible,      // proven: a violated constraint whose normal is a nonnegative combination of active ones
  kUnbounded,       // proven (P singular only): a recession direction d with Pd = 0, q'd < 0
  kIterationLimit,  // max_iterations or max_proximal_iterations reached; x is the last iterate
  kNumericalError,  // P not positive semidefinite, or a breakdown; see message
  kInvalidInput,    // sizes disagree, NaN data or invalid settings; see message
};
std::string_view ToString(QpStatus status);

// Side of each variable bound and each row in the working set:
// -1 = at lower bound, +1 = at upper bound, 0 = inactive.
struct WorkingSet {
  std::vector<signed char> bounds, rows;
};

struct QpResult {
  QpStatus status = QpStatus::kNumericalError;
  std::string message = "Solve was not called";
  Eigen::VectorXd x;
  // Multipliers with  P x + q + A'y + w = 0:  y_r >= 0 at row_upper, <= 0 at row_lower, 0 if inactive;
  // w (bound_duals) the same for the variable bounds. (Ipopt's sign convention for lambda and z_U - z_L.)
  Eigen::VectorXd row_duals, bound_duals;
  double objective = std::numeric_limits<double>::quiet_NaN();  // 1/2 x'Px + q'x
  int iterations = 0;            // working-set changes (adds and drops), all proximal iterations together
  int proximal_iterations = 0;   // 0 when P is positive definite
  WorkingSet working_set;
  double primal_residual = std::numeric_limits<double>::quiet_NaN();  // max bound/row violation at x
  double dual_residual = std::numeric_limits<double>::quiet_NaN();    // |P x + q + A'y + w|_inf

  std::string BriefReport() const;
};

}  // namespace overtake::qp
