#include <algorithm>
#include <cmath>
#include <sstream>

#include "formulation/plan.h"
#include "solvers/qp/dual_bound.h"
#include "solvers/rounding/pipeline_steps.h"

namespace overtake::rounding {
namespace {

using formulation::Instance;
using formulation::kOncomingLane;
using formulation::kOwnLane;

bool AllFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
}

// Replaces the per-step sides of every maximal run of steps in p's lane by one side: the
// step-0 side when the run starts at step 1 in the ego's initial lane, else the run's first.
void MakeRunsConsistent(const Instance& instance, const std::vector<int>& lane, Sides& sides) {
  const int horizon = instance.horizon;
  for (int p = 0; p < static_cast<int>(instance.vehicles.size()); ++p) {
    const auto& veh = instance.vehicles[p];
    const signed char initial = instance.ego.s > veh.s[0] ? 1 : -1;
    signed char run_side = 0;
    for (int j = 1; j <= horizon; ++j) {
      if (lane[j - 1] != veh.lane) {
        run_side = 0;
        continue;
      }
      if (run_side == 0) run_side = (j == 1 && instance.ego.lane == veh.lane) ? initial : sides[p][j - 1];
      sides[p][j - 1] = run_side;
    }
  }
}

}  // namespace

RelaxedPoint Relax(const Instance& instance, const formulation::BigMEncoding& encoding, const RelaxationEngine& engine,
                   const TimeBudget& budget) {
  RelaxedPoint out;
  out.result = engine(encoding.qp, budget);
  const RelaxationResult& r = out.result;
  std::ostringstream note;
  note << "relaxation " << ToString(r.status) << " (" << r.message << ")";
  out.note = note.str();
  out.usable = static_cast<int>(r.x.size()) == encoding.qp.num_variables && AllFinite(r.x);
  if (r.status == RelaxationStatus::kOptimal && out.usable) {
    out.bound = qp::DualBound(encoding.qp, r.row_duals, r.bound_duals);
    if (!out.bound && std::isfinite(r.objective)) out.bound = r.objective;
  }
  out.u.assign(instance.horizon, std::clamp(instance.ego.v, 0.0, instance.limits.v_max));
  if (out.usable)
    for (int j = 1; j <= instance.horizon; ++j) out.u[j - 1] = r.x[encoding.UIndex(j)];
  return out;
}

std::vector<int> RoundLanes(const PipelineContext& context, double theta) {
  const int horizon = context.instance.horizon;
  std::vector<int> lane(horizon, context.instance.ego.lane);
  if (!context.relaxed.usable) return lane;
  const std::vector<double>& x = context.relaxed.result.x;
  for (int j = 1; j <= horizon; ++j) lane[j - 1] = x[context.encoding.LaneIndex(j)] >= theta ? kOncomingLane : kOwnLane;
  return lane;
}

Sides RoundSides(const Instance& instance, const formulation::ReachableSet& reachable, const std::vector<int>& lane,
                 const std::vector<double>& relaxed_u, bool consistent) {
  const int horizon = instance.horizon;
  const std::vector<double> s = formulation::EgoPositions(instance, relaxed_u);
  const bool have_reach = !reachable.empty && static_cast<int>(reachable.s_min.size()) == horizon + 1;
  Sides sides(instance.vehicles.size(), std::vector<signed char>(horizon, 0));
  for (int p = 0; p < static_cast<int>(instance.vehicles.size()); ++p) {
    const auto& veh = instance.vehicles[p];
    const double f = veh.lane == kOncomingLane ? instance.EgoSpeedFactor() : 0.0;
    for (int j = 1; j <= horizon; ++j) {
      if (lane[j - 1] != veh.lane) continue;
      signed char side = s[j] > veh.s[j] ? 1 : -1;
      if (have_reach) {
        const double c0 = instance.Clearance(p, j);
        // behind needs ŝ - s - c0 - f u >= 0: at best at the slowest profile;
        // ahead needs s - f u >= ŝ + c0: at most s_max - f v_min.
        const bool behind_possible = veh.s[j] - reachable.s_min[j] - c0 - f * reachable.v_min[j] >= 0.0;
        const bool ahead_possible = reachable.s_max[j] - f * reachable.v_min[j] - veh.s[j] - c0 >= 0.0;
        if (side > 0 && !ahead_possible && behind_possible) side = -1;
        if (side < 0 && !behind_possible && ahead_possible) side = 1;
      }
      sides[p][j - 1] = side;
    }
  }
  if (consistent) MakeRunsConsistent(instance, lane, sides);
  return sides;
}

Sides SidesFor(const PipelineContext& context, const std::vector<int>& lane, bool consistent) {
  Sides sides = RoundSides(context.instance, context.reachable, lane, context.relaxed.u, consistent);
  if (context.settings.sides_from_binaries && context.relaxed.usable) {
    const formulation::BigMEncoding& encoding = context.encoding;
    for (int k = 0; k < static_cast<int>(encoding.sides.size()); ++k) {
      const auto [p, j] = encoding.sides[k];
      if (sides[p][j - 1] != 0) sides[p][j - 1] = context.relaxed.result.x[encoding.SideIndex(k)] >= 0.5 ? 1 : -1;
    }
  }
  return sides;
}

}  // namespace overtake::rounding
