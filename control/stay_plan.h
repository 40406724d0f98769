// The own lane always holds a plan: stay in it and brake. The paper's own-lane rows (C3) are
// hard, so a vehicle that cuts in or brakes inside the margin M0 + Mv v̂/v̄ + ... makes every
// own-lane plan infeasible, and the oncoming lane becomes the only feasible lane: an escape,
// not an overtake. Here the margin of such a vehicle shrinks, step by step, to what the
// stay-and-brake plan keeps; the physical safety of the shrunk margin is the safety shield's
// (safety_shield.h), which keeps a stopping distance to every vehicle ahead.
#pragma once

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace overtake::control {

// u(j) = clamp(v0 - b Ts j, 0, v̄), D(j) = 0: braking at b in the own lane to a stop.
// Keeps (C1) and, for b <= -A_min and v0 - v̄ <= -A_min Ts, (C2).
formulation::Plan StayAndBrakePlan(const formulation::Instance& instance, double decel);

// Moves the own-lane vehicles' predictions so that `plan` (all in the own lane) keeps their
// rows (C3): for a vehicle ahead (ŝp(0) >= s0) at the steps where ŝp(j) - s(j) < Lp + mp(j),
// ŝp(j) = s(j) + Lp + mp(j); for a vehicle behind, ŝp(j) = s(j) - Lp - mp(j) where
// s(j) - ŝp(j) < Lp + mp(j). Ahead or behind (of s(j)) is read at the first step j the vehicle is not inert
// (a planned vehicle that enters the lane later, plan_prediction.h); inert steps stay. Returns the number of rows moved (0: the paper's margins hold).
int ShrinkOwnLaneMargins(formulation::Instance& instance, const formulation::Plan& plan);

}  // namespace overtake::control
