// The disjunctions of one step, resolved into a short list of convex options.
//
// At step j with D(j) = 0, (C3) asks s(j) to avoid every open interval
// (ŝp(j) - Cp, ŝp(j) + Cp), Cp = Lp + mp(j), of the own-lane vehicles. The allowed set is
// the complement of their union: closed gaps [low, high] between merged intervals. Picking
// a gap fixes the ahead/behind side of every own-lane vehicle at once (ahead of those below
// the gap, behind those above), so the gaps are exactly the consistent side assignments.
//
// With D(j) = 1, (C4) widens every oncoming interval by f u(j), f = Ml/v̄. A point (s, u)
// is allowed iff x = s - f u(j) lies outside every unwidened interval and s + f u(j) stays
// below the next one, so with the gaps [A, B] of the unwidened union the options are
//   A <= s(j) - f u(j)   and   s(j) + f u(j) <= B,
// with A the largest ŝq + Cq below the gap and B the smallest ŝq - Cq above it.
// Dominance: D(j) enters only step j's constraints and the term γ2 D(j), so a plan with
// D(j) = 1 at a position s(j) that lies in an own-lane gap stays feasible, and costs γ2 less,
// with D(j) = 0. Some optimal plan therefore uses the oncoming lane only where s(j) lies in a
// merged own-lane interval [M.low, M.high] (its closure), and each oncoming option is one
// oncoming gap intersected with one such interval. (This cuts the free choices of lane
// before and after an overtake, which no convex bound can tell apart.)
// Options outside the reachable set of (C1)-(C2) are dropped (they hold no feasible plan).
#pragma once

#include <limits>
#include <vector>

#include "formulation/instance.h"
#include "formulation/reachable_set.h"

namespace overtake::solvers::bnb {

struct StepOption {
  int lane = 0;        // D(j)
  double s_low = 0.0;  // s_low <= s(j) <= s_high: the own-lane gap (lane 0) or the own-lane
  double s_high = 0.0; //   interval the ego passes beside (lane 1); either may be infinite
  double low = 0.0;    // lane 1 only: s(j) - f u(j) >= low  (may be -inf)
  double high = 0.0;   // lane 1 only: s(j) + f u(j) <= high (may be +inf)
  // Positions s(j) the option allows within the reachable set: [s_low, s_high] for lane 0,
  // [max(s_low, low + f v_min(j)), min(s_high, high - f v_min(j))] for lane 1.
  double range_low = 0.0, range_high = 0.0;
  // Bounds s(j) - f u(j) >= minus_low and s(j) + f u(j) <= plus_high of every plan through the
  // option (found by joint_reach.h; infinite until then).
  double minus_low = -std::numeric_limits<double>::infinity();
  double plus_high = std::numeric_limits<double>::infinity();
};

struct StepOptions {
  // options[j] for j = 1..H (options[0] is empty). An empty list proves infeasibility.
  std::vector<std::vector<StepOption>> options;
  double ego_speed_factor = 0.0;  // f = Ml / v̄
  // One-step advance bounds s(j) - s(j-1) in [advance_min[j], advance_max[j]]:
  // Ts (v_min(j-1) + v_min(j)) / 2 and Ts (v_max(j-1) + v_max(j)) / 2 of the reachable set.
  std::vector<double> advance_min, advance_max;
  // Per step, the least minus_low and the largest plus_high of its options: bounds on
  // s(j) ∓ f u(j) of every plan (infinite until joint_reach.h sets them).
  std::vector<double> minus_low, plus_high;
};

StepOptions ComputeStepOptions(const formulation::Instance& instance, const formulation::ReachableSet& reachable);

}  // namespace overtake::solvers::bnb
