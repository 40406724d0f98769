#include "solvers/backend.h"

#include <time.h>

#include <algorithm>
#include <exception>

#include "formulation/feasibility.h"
#include "formulation/instance_io.h"

namespace overtake::solvers {
namespace {

// CPU time of the calling thread, ms.
double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

}  // namespace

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
    const double cpu_start = ThreadCpuMs();
    result = SolveValidated(instance, options, deadline);
    result.solve_time_ms = deadline.ElapsedMs();
    result.cpu_time_ms = ThreadCpuMs() - cpu_start;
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
