#include "solvers/qp/qp_result.h"

#include <sstream>

namespace overtake::qp {

std::string_view ToString(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kUnbounded: return "unbounded";
    case QpStatus::kIterationLimit: return "iteration_limit";
    case QpStatus::kNumericalError: return "numerical_error";
    case QpStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

std::string QpResult::BriefReport() const {
  std::ostringstream out;
  out << "QP " << ToString(status) << ": objective " << objective << ", " << iterations << " working-set changes, "
      << proximal_iterations << " proximal iterations, residuals primal " << primal_residual << " dual "
      << dual_residual << " (" << message << ")";
  return out.str();
}

}  // namespace overtake::qp
