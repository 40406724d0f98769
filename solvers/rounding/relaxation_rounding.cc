#include "solvers/rounding/relaxation_rounding.h"

#include <cmath>
#include <string>

#include "solvers/rounding/pipeline_steps.h"

namespace overtake::rounding {
namespace {

// Status of the Solution when no plan was found, from what happened to the relaxation.
solvers::Status NoPlanStatus(RelaxationStatus relaxation, bool time_expired) {
  if (time_expired) return solvers::Status::kTimeLimit;
  switch (relaxation) {
    case RelaxationStatus::kLimit:
    case RelaxationStatus::kTimeLimit: return solvers::Status::kTimeLimit;
    case RelaxationStatus::kFailure: return solvers::Status::kError;
    case RelaxationStatus::kOptimal:
    case RelaxationStatus::kInfeasible: return solvers::Status::kNoSolution;
  }
  return solvers::Status::kNoSolution;
}

std::string StepName(CandidateStep step) {
  switch (step) {
    case CandidateStep::kRounding: return "rounding";
    case CandidateStep::kSweep: return "sweep";
    case CandidateStep::kR1: return "R1";
    case CandidateStep::kR2: return "R2";
    case CandidateStep::kR3: return "R3";
  }
  return "?";
}

// The search statistics and the rounding trail of a finished pool.
solvers::SearchStats Stats(const CandidatePool& pool, const RelaxedPoint& relaxed) {
  solvers::SearchStats stats;
  stats.nodes_explored = 1 + pool.polishes();
  stats.qps_solved = 1 + pool.polishes();
  stats.root_bound = relaxed.bound;
  solvers::RoundingTrail trail;
  for (CandidateStep step : pool.repairs_tried()) trail.repairs_tried.push_back(StepName(step));
  if (pool.has_plan()) {
    stats.first_incumbent_ms = pool.first_plan_ms();
    const CandidateOrigin& origin = pool.plan_origin();
    trail.plan_step = StepName(origin.step);
    if (std::isfinite(origin.threshold)) trail.threshold = origin.threshold;
    trail.consistent_sides = origin.consistent_sides;
    trail.return_step = origin.return_step;
  }
  stats.rounding = std::move(trail);
  return stats;
}

}  // namespace

solvers::Solution RunRoundingPipeline(const formulation::Instance& instance, const RelaxationEngine& engine,
                                      const PipelineSettings& settings, const TimeBudget& budget) {
  solvers::Solution solution;
  solution.exact = false;
  const formulation::ReachableSet reachable = formulation::ComputeReachableSet(instance);
  if (reachable.empty) {
    // (C1)-(C2) alone have no solution; a heuristic still only says `no_solution`.
    solution.status = solvers::Status::kNoSolution;
    solution.message = "no speed profile satisfies (C1)-(C2): v0 + A_min Ts > v_max";
    solution.stats.rounding = solvers::RoundingTrail{};
    return solution;
  }
  const formulation::BigMEncoding encoding = formulation::EncodeBigM(instance, reachable);

  // 1. Relaxation.
  const RelaxedPoint relaxed = Relax(instance, encoding, engine, budget);
  solution.bound = relaxed.bound;
  const PipelineContext context{instance, reachable, encoding, relaxed, settings, budget};
  CandidatePool pool(context);
  if (relaxed.result.status != RelaxationStatus::kTimeLimit && !budget.Expired()) {
    // 2.-3. Rounding and polish (only when there is a relaxed point to round), the sweep.
    const std::vector<int> rounded = RoundLanes(context, settings.threshold);
    if (relaxed.usable) PolishRounding(context, rounded, &pool);
    // 4. Repairs, the first that yields a plan wins.
    if (!pool.has_plan() && (settings.repair || !relaxed.usable)) Repair(context, rounded, &pool);
  }

  solution.nodes = 1 + pool.polishes();  // the relaxation and every polish QP
  solution.stats = Stats(pool, relaxed);
  if (pool.has_plan()) {
    solution.status = solvers::Status::kFeasible;
    solution.plan = pool.plan();
    solution.objective = pool.objective();
    solution.message = "plan from " + pool.plan_origin().Describe() + "; " + relaxed.note;
    return solution;
  }
  const bool expired = budget.Expired();
  solution.status = NoPlanStatus(relaxed.result.status, expired);
  solution.message = relaxed.note;
  if (expired) solution.message += "; time limit reached";
  if (!pool.last_failure().empty()) solution.message += "; last attempt " + pool.last_failure();
  return solution;
}

}  // namespace overtake::rounding
