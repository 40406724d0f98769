#include "control/needed_sight.h"

#include <algorithm>
#include <limits>

#include "control/candidate_problems.h"
#include "control/controller.h"

namespace overtake::control {

std::optional<formulation::Instance> PassProblemWithSight(Situation s, double sight, const ControlSettings& settings,
                                                          const CavSettings& cav) {
  s.oncoming_sight = s.fast_sight = sight;
  return OwnLaneProblemsOf(s, settings, cav).pass;
}

namespace {

// Whether `pass` has a plan; counts the solve.
bool SolvesWithPlan(const formulation::Instance& pass, const ControlSettings& settings, solvers::Backend& backend,
                    int& solves) {
  solvers::SolveOptions options;
  options.time_limit_ms = settings.time_limit_ms;
  ++solves;
  const solvers::Solution solution = backend.Solve(pass, options);
  return solvers::HasPlan(solution.status) && !solution.plan.u.empty();
}

// Whether the pass problem of `s` with sight `sight` has a plan (none: false).
bool PassFeasibleWithSight(const Situation& s, double sight, const ControlSettings& settings, const CavSettings& cav,
                           solvers::Backend& backend, int& solves) {
  const std::optional<formulation::Instance> pass = PassProblemWithSight(s, sight, settings, cav);
  return pass && SolvesWithPlan(*pass, settings, backend, solves);
}

// `s` without its known opposite-direction vehicles in the oncoming lane (selected and instance
// rows, which come in the same order).
Situation WithoutOncomingTraffic(const Situation& s) {
  Situation out = s;
  out.selected.clear();
  out.instance.vehicles.clear();
  const int n = SelectedRows(s, s.instance);
  for (int p = 0; p < static_cast<int>(s.instance.vehicles.size()); ++p) {
    const bool oncoming = p < n && s.selected[p].lane == formulation::kOncomingLane &&
                          s.selected[p].track.state.dir != s.ego.dir;
    if (oncoming) continue;
    if (p < n) out.selected.push_back(s.selected[p]);
    out.instance.vehicles.push_back(s.instance.vehicles[p]);
  }
  return out;
}

}  // namespace

std::optional<NeededSight> MeasureNeededSight(const Situation& situation, const ControlSettings& settings,
                                              const CavSettings& cav, solvers::Backend& backend, double resolution) {
  if (situation.instance.ego.lane != formulation::kOwnLane || !BehindSlowerLeader(situation)) return std::nullopt;
  const Situation& s = situation;
  const double road_end = s.frame.ToRoadEnd(s.ego.x);
  const std::optional<formulation::Instance> seeing_all = PassProblemWithSight(s, road_end, settings, cav);
  if (!seeing_all) return std::nullopt;
  NeededSight out;
  if (!(road_end > 0) || !SolvesWithPlan(*seeing_all, settings, backend, out.solves)) {
    out.sight = std::numeric_limits<double>::infinity();
    const bool free = PassFeasibleWithSight(WithoutOncomingTraffic(s), road_end, settings, cav, backend, out.solves);
    out.blocked = free ? PassBlock::kOncoming : PassBlock::kOwnLane;
    return out;
  }
  // Invariant: infeasible at lo (or lo = 0), feasible at hi.
  double lo = 0.0, hi = road_end;
  while (hi - lo > resolution) {
    const double mid = (lo + hi) / 2;
    (PassFeasibleWithSight(s, mid, settings, cav, backend, out.solves) ? hi : lo) = mid;
  }
  out.sight = hi;
  return out;
}

}  // namespace overtake::control
