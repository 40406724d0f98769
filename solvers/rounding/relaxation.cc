#include "solvers/rounding/relaxation.h"

#include <algorithm>
#include <cmath>

namespace overtake::rounding {

std::string_view ToString(RelaxationStatus status) {
  switch (status) {
    case RelaxationStatus::kOptimal: return "optimal";
    case RelaxationStatus::kInfeasible: return "infeasible";
    case RelaxationStatus::kLimit: return "iteration_limit";
    case RelaxationStatus::kTimeLimit: return "time_limit";
    case RelaxationStatus::kFailure: return "failure";
  }
  return "unknown";
}

double TimeBudget::RemainingMs() const {
  if (!std::isfinite(limit_ms)) return limit_ms;
  return std::max(0.0, limit_ms - deadline->ElapsedMs());
}

}  // namespace overtake::rounding
