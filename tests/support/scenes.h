// Hand-made instances and prediction builders shared by the tests of every layer.
// Everything is on the ego's axis: an oncoming vehicle's ŝ decreases over the horizon.
#pragma once

#include <string>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace overtake::test_support {

using formulation::Instance;
using formulation::Plan;
using formulation::Vehicle;

// A speed prediction: v̂(0) = speed, changing by `slope` m/s² for `hold_steps` steps,
// then constant, clamped to [0, v_cap]:  v̂(j) = clamp(speed + slope Ts min(j, hold_steps), 0, v_cap).
struct SpeedProfile {
  double speed = 10.0;  // v̂(0), m/s
  double slope = 0.0;   // m/s² during the first hold_steps steps
  int hold_steps = 0;   // H_a
  double v_cap = 20.0;  // upper clamp, m/s
};

// A vehicle of `lane` starting at ŝ(0) = s0, its positions integrated with the trapezoid rule
// along its own direction:  ŝ(j+1) = ŝ(j) ± Ts (v̂(j) + v̂(j+1)) / 2  (+ own lane, - oncoming).
Vehicle PredictedVehicle(const std::string& id, int lane, double s0, const SpeedProfile& speed,
                         int horizon, double dt, double length = 5.0);

// Constant-speed shorthand of PredictedVehicle.
Vehicle ConstantSpeedVehicle(const std::string& id, int lane, double s0, double speed, int horizon,
                             double dt, double length = 5.0);

// The paper's data (H, Ts = 0.5, v̄ 20, A 4/-9, weights 1/2/0.5, margins 10/5/5/10) with the
// ego at s = 0, v = `ego_speed`, in its own lane, and no vehicles.
Instance EmptyRoad(int horizon = 20, double ego_speed = 15.0);

// EmptyRoad plus one own-lane leader 40 m ahead at 10 m/s ("own.lead1").
Instance SlowLeader(int horizon = 20);

// SlowLeader plus an oncoming vehicle 300 m ahead at 15 m/s ("onc.1").
Instance LeaderAndOncoming(int horizon = 20);

// Infeasible by construction: the ego (oncoming lane, 12 m/s) is beside two own-lane vehicles
// 20 m apart (less than either clearance), and an oncoming vehicle 40 m ahead closes in, so at
// step 1 every reachable position is forbidden in both lanes.
Instance SqueezedMidOvertake(int horizon = 20);

// A plan holding u(j) = speed and D(j) = lane for j = 1..H.
Plan ConstantPlan(int horizon, double speed, int lane);

}  // namespace overtake::test_support
