#include "solvers/enumeration/enum_backend.h"

#include "formulation/feasibility.h"
#include "formulation/reachable_set.h"
#include "solvers/enumeration/lane_sequences.h"
#include "solvers/enumeration/side_search.h"

namespace overtake::solvers::enumeration {

std::vector<SettingField> EnumSettings::Fields() {
  std::vector<SettingField> fields = {
      {"max_switches", "lane switches allowed per horizon (>= horizon: every sequence, exact)", &max_switches},
  };
  for (SettingField& f : limits.Fields()) fields.push_back(std::move(f));
  fields.push_back(QpPathField(&qp));
  return fields;
}

bool EnumSettings::IsValid(std::string* why) const {
  if (max_switches < 0) return *why = "max_switches: expected an integer >= 0", false;
  return limits.IsValid(why);
}

Solution EnumBackend::SolveValidated(const formulation::Instance& instance, const SolveOptions& options,
                                     const Deadline& deadline) {
  Solution out;
  out.message.clear();
  const bool all_sequences = IsExact(instance);
  out.exact = all_sequences;
  const formulation::ReachableSet reachable = formulation::ComputeReachableSet(instance);
  if (reachable.empty) {
    out.status = Status::kInfeasible;  // proven for every sequence alike
    out.message = "no speed profile satisfies (C1)-(C2): v0 + A_min Ts > v_max";
    return out;
  }
  Incumbent incumbent;
  if (options.warm_start != nullptr && formulation::CheckFeasibility(instance, *options.warm_start).feasible) {
    incumbent.found = true;
    incumbent.plan = *options.warm_start;
    incumbent.objective = formulation::Objective(instance, incumbent.plan);
  }
  SideSearch search(instance, reachable, settings_.qp);
  SideSearchStats stats;
  bool stopped = false;
  for (const std::vector<int>& lanes : LaneSequences(instance.horizon, instance.ego.lane, settings_.max_switches)) {
    if (deadline.Expired() || stats.search.nodes_explored >= settings_.limits.node_limit) {
      stopped = true;
      break;
    }
    search.Solve(lanes, settings_.limits, deadline, &incumbent, &stats);
  }
  stopped = stopped || stats.stopped;
  out.nodes = stats.search.nodes_explored;
  out.stats = stats.search;
  if (incumbent.found && !out.stats.first_incumbent_ms) out.stats.first_incumbent_ms = 0.0;  // the warm start
  const bool proven = all_sequences && !stopped && !stats.uncertain;
  const std::string limit =
      stats.search.nodes_explored >= settings_.limits.node_limit ? "the node limit" : "the time limit";
  if (incumbent.found) {
    out.plan = incumbent.plan;
    out.objective = incumbent.objective;
    out.status = proven ? Status::kOptimal : Status::kFeasible;
    if (proven) out.bound = std::min(incumbent.objective, stats.least_open_bound);
    if (stopped) out.message = "stopped by " + limit + "; optimality not proven";
    else if (!all_sequences) out.message = "searched only sequences with at most " +
                                           std::to_string(settings_.max_switches) + " lane switches";
  } else if (proven) {
    out.status = Status::kInfeasible;
    out.message = "every lane sequence was proven infeasible";
  } else if (stopped) {
    out.status = Status::kTimeLimit;
    out.message = "stopped by " + limit + " before any feasible plan was found";
  } else if (stats.uncertain) {
    out.status = Status::kError;
    out.message = "a QP failed; infeasibility not proven";
  } else {
    out.status = Status::kNoSolution;
    out.message = "no plan with at most " + std::to_string(settings_.max_switches) + " lane switches";
  }
  return out;
}

}  // namespace overtake::solvers::enumeration
