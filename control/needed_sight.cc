#include "control/needed_sight.h"

#include "control/candidate_problems.h"
#include "control/controller.h"

namespace overtake::control {
namespace {

// Whether the pass problem of `s` with the unknown part of the oncoming lane `sight` m ahead
// (both sights: one unseen vehicle at cav.unseen_speed) has a plan.
bool PassFeasibleAt(Situation& s, double sight, const ControlSettings& settings, const CavSettings& cav,
                    solvers::Backend& backend, int& solves) {
  s.oncoming_sight = s.fast_sight = sight;
  const OwnLaneProblems own = OwnLaneProblemsOf(s, settings, cav);
  if (!own.pass) return false;
  solvers::SolveOptions options;
  options.time_limit_ms = settings.time_limit_ms;
  ++solves;
  const solvers::Solution solution = backend.Solve(*own.pass, options);
  return solvers::HasPlan(solution.status) && !solution.plan.u.empty();
}

}  // namespace

std::optional<NeededSight> MeasureNeededSight(const Situation& situation, const ControlSettings& settings,
                                              const CavSettings& cav, solvers::Backend& backend, double resolution) {
  if (situation.instance.ego.lane != formulation::kOwnLane || !BehindSlowerLeader(situation)) return std::nullopt;
  Situation s = situation;
  const double road_end = s.frame.road_length - s.frame.S(s.ego.x);
  NeededSight out;
  if (!(road_end > 0) || !PassFeasibleAt(s, road_end, settings, cav, backend, out.solves)) return std::nullopt;
  // Invariant: infeasible at lo (or lo = 0), feasible at hi.
  double lo = 0.0, hi = road_end;
  while (hi - lo > resolution) {
    const double mid = (lo + hi) / 2;
    (PassFeasibleAt(s, mid, settings, cav, backend, out.solves) ? hi : lo) = mid;
  }
  out.sight = hi;
  return out;
}

}  // namespace overtake::control
