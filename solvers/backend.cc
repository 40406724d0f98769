#include "solvers/backend.h"

#include <time.h>

#include <algorithm>
#include <exception>

#include "formulation/feasibility.h"
#include "formulation/instance_io.h"

namespace overtake::solvers {
namespace {

// Weights all below this are solved scaled (WeightScale).
constexpr double kTinyWeights = 1e-3;

// The objective scaled by 1 / max(γ1, γ2, γ3) when every weight is below kTinyWeights and one
// is positive (else 1): the minimisers are the same (a positive factor), and the node QPs'
// proximal iterations, whose weight scales with P but not with q, reach the optimum (with
// γ3 = 0 and γ1 = 8e-13 they crept towards it at q / ρ = 8e-9 per iteration and stopped at
// their cap: fuzz/known/flat_lp.json).
double WeightScale(const formulation::Instance& in) {
  const formulation::Weights& w = in.weights;
  const double largest = std::max({w.speed, w.lane, w.smooth});
  return largest > 0 && largest < kTinyWeights ? 1.0 / largest : 1.0;
}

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
    const double scale = WeightScale(instance);
    if (scale == 1.0) {
      result = SolveValidated(instance, options, deadline);
    } else {
      formulation::Instance scaled = instance;
      scaled.weights.speed *= scale, scaled.weights.lane *= scale, scaled.weights.smooth *= scale;
      result = SolveValidated(scaled, options, deadline);
      if (result.bound) *result.bound /= scale;
      if (result.stats.root_bound) *result.stats.root_bound /= scale;
    }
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
