#include "tests/support/scenes.h"

#include <algorithm>

namespace overtake::test_support {

using formulation::kOncomingLane;
using formulation::kOwnLane;

Vehicle PredictedVehicle(const std::string& id, int lane, double s0, const SpeedProfile& speed,
                         int horizon, double dt, double length) {
  Vehicle veh;
  veh.id = id;
  veh.lane = lane;
  veh.length = length;
  const double direction = lane == kOncomingLane ? -1.0 : 1.0;
  veh.s.resize(horizon + 1);
  veh.v.resize(horizon + 1);
  for (int j = 0; j <= horizon; ++j) {
    const double change = speed.slope * dt * std::min(j, speed.hold_steps);
    veh.v[j] = std::clamp(speed.speed + change, 0.0, speed.v_cap);
    veh.s[j] = j == 0 ? s0 : veh.s[j - 1] + direction * dt * (veh.v[j - 1] + veh.v[j]) / 2.0;
  }
  return veh;
}

Vehicle ConstantSpeedVehicle(const std::string& id, int lane, double s0, double speed, int horizon,
                             double dt, double length) {
  return PredictedVehicle(id, lane, s0, {.speed = speed, .v_cap = std::max(speed, 20.0)}, horizon, dt,
                          length);
}

Instance EmptyRoad(int horizon, double ego_speed) {
  Instance in;  // the in-class defaults are the paper's data
  in.horizon = horizon;
  in.ego = {.s = 0.0, .v = ego_speed, .lane = kOwnLane, .length = 5.0};
  return in;
}

Instance SlowLeader(int horizon) {
  Instance in = EmptyRoad(horizon);
  in.vehicles.push_back(ConstantSpeedVehicle("own.lead1", kOwnLane, 40.0, 10.0, horizon, in.dt));
  return in;
}

Instance LeaderAndOncoming(int horizon) {
  Instance in = SlowLeader(horizon);
  in.vehicles.push_back(ConstantSpeedVehicle("onc.1", kOncomingLane, 300.0, 15.0, horizon, in.dt));
  return in;
}

Instance SqueezedMidOvertake(int horizon) {
  // Step 1: u(1) in [12 - 4.5, 12 + 2] so s(1) in [4.875, 6.5]. The follower is at ŝ(1) = 0.5
  // with clearance 5 + 10 + 5·11/20 = 17.75, covering (-17.25, 18.25). The oncoming vehicle is
  // at ŝ(1) = 32.5 with clearance 5 + 10 + 5·15/20 + 10·15/20 = 26.25 plus (10/20) u(1) >= 3.75,
  // covering at least (2.5, 62.5).
  Instance in = EmptyRoad(horizon, 12.0);
  in.ego.lane = kOncomingLane;
  in.vehicles.push_back(ConstantSpeedVehicle("own.follow", kOwnLane, -5.0, 11.0, horizon, in.dt));
  in.vehicles.push_back(ConstantSpeedVehicle("own.lead1", kOwnLane, 15.0, 11.0, horizon, in.dt));
  in.vehicles.push_back(ConstantSpeedVehicle("onc.1", kOncomingLane, 40.0, 15.0, horizon, in.dt));
  return in;
}

Plan ConstantPlan(int horizon, double speed, int lane) {
  return Plan{std::vector<double>(horizon, speed), std::vector<int>(horizon, lane)};
}

}  // namespace overtake::test_support
