#include "solvers/backend.h"

#include <algorithm>
#include <exception>

#include "formulation/feasibility.h"
#include "formulation/instance_io.h"

namespace overtake::solvers {

Solution Backend::Solve(const formulation::Instance& instance, const SolveOptions& options) {
  Solution result;
  result.backend = std::string(name());
  try {
    formulation::ValidateInstance(instance);
  } catch (const formulation::InstanceError& e) {
    result.message = e.what();
    return result;
  }
  double limit = TimeLimitMs();
  if (options.time_limit_ms) limit = std::min(limit, *options.time_limit_ms);
  try {
    const Deadline deadline(limit);
    result = SolveValidated(instance, options, deadline);
    result.solve_time_ms = deadline.ElapsedMs();
  } catch (const std::exception& e) {
    result = Solution{};
    result.message = std::string("backend failed: ") + e.what();
  }
  result.backend = std::string(name());
  if (!HasPlan(result.status)) return result;

  const formulation::FeasibilityReport check = formulation::CheckFeasibility(instance, result.plan);
  if (!check.feasible) {
    result.status = Status::kError;
    result.message = "backend returned a plan that fails the feasibility check: " + check.message;
    return result;
  }
  result.objective = formulation::Objective(instance, result.plan);
  return result;
}

}  // namespace overtake::solvers
