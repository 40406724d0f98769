// The safety shield: the last check between a decision and the actuators, whatever decided
// (the MI-MPC, a fallback). It keeps two invariants of Responsibility-Sensitive Safety on the
// current tracks of the selected vehicles (safe_distance.h):
//  1. stopping distance: in the lane the CAV drives in during the period, u(1) is capped so
//     that the CAV can still stop behind the worst-case stop of every same-direction vehicle
//     ahead (MaxSafeSpeed; the next period brakes at b_e if needed);
//  2. no cut-in: the CAV returns to its own lane only with the follower's comfort gap behind
//     it (FollowerComfortGap at the CAV's speed) and a free gap ahead, unless an oncoming
//     vehicle is closer than the emergency head-on time, when any physically free gap is taken;
//     the unseen vehicle at the sight end counts as one (it is what enters at the road end).
// A CAV changes lanes only into a gap that is physically free (>= g_min on both sides), and
// brakes at fallback_decel when an oncoming vehicle in the lane it drives is closer than the
// emergency head-on time.
#pragma once

#include "control/safe_distance.h"
#include "control/settings.h"
#include "control/situation.h"

namespace overtake::control {

// What the shield changed.
struct ShieldOutcome {
  bool speed_capped = false;   // u(1) lowered to keep the stopping distance
  bool change_vetoed = false;  // a lane change refused (no safe gap): the CAV keeps its lane
};

// Adjusts a decision's target speed u(1) and lane D(1) in place (settings: Ts = period,
// A_min, safety model, emergency head-on time; unseen_speed: cav.unseen_speed, the fastest an
// unseen oncoming vehicle may come).
ShieldOutcome ApplySafetyShield(const Situation& situation, const ControlSettings& settings, double unseen_speed,
                                double& target_speed, int& target_lane);

}  // namespace overtake::control
