#include "solvers/bnb/bnb_backend.h"

#include "formulation/feasibility.h"
#include "formulation/reachable_set.h"
#include "solvers/bnb/disjunctive_search.h"
#include "solvers/bnb/joint_reach.h"
#include "solvers/bnb/step_options.h"

namespace overtake::solvers::bnb {

Solution BnbBackend::SolveValidated(const formulation::Instance& instance, const SolveOptions& options,
                                    const Deadline& deadline) {
  Solution out;
  out.exact = true;
  out.message.clear();
  const formulation::ReachableSet reachable = formulation::ComputeReachableSet(instance);
  if (reachable.empty) {
    out.status = Status::kInfeasible;
    out.message = "no speed profile satisfies (C1)-(C2): v0 + A_min Ts > v_max";
    return out;
  }
  StepOptions step_options = ComputeStepOptions(instance, reachable);
  TightenByJointReach(instance, &step_options);

  // A feasible warm start (e.g. the previous period's plan, shifted) seeds the pruning.
  const formulation::Plan* incumbent = nullptr;
  double incumbent_objective = 0.0;
  if (options.warm_start != nullptr && formulation::CheckFeasibility(instance, *options.warm_start).feasible) {
    incumbent = options.warm_start;
    incumbent_objective = formulation::Objective(instance, *incumbent);
  }

  DisjunctiveSearch search(instance, step_options, settings_.limits, settings_.qp);
  const SearchResult r = search.Run(deadline, incumbent, incumbent_objective);
  out.nodes = r.stats.nodes_explored;
  out.stats = r.stats;
  out.message = r.message;
  if (r.has_plan) {
    out.plan = r.plan;
    out.objective = r.objective;
    out.bound = r.bound;
    out.status = r.complete && r.certified ? Status::kOptimal : Status::kFeasible;
    if (!r.complete) out.message = "stopped by a limit; the plan's optimality is not proven";
  } else if (r.complete && r.certified) {
    out.status = Status::kInfeasible;
    if (out.message.empty()) out.message = "every node was proven infeasible";
  } else if (!r.complete) {
    out.status = Status::kTimeLimit;
    out.bound = r.bound;
    out.message = "stopped by a limit before any feasible plan was found";
  } else {
    out.status = Status::kError;
    out.message = "no plan found and infeasibility not proven: " + r.message;
  }
  return out;
}

}  // namespace overtake::solvers::bnb
