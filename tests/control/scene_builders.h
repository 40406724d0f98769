// Hand-made scenes for the sim unit tests.
#pragma once

#include <string>

#include "control/scene.h"
#include "control/situation.h"
#include "control/tracks.h"

namespace overtake::control::testing {

inline VehicleState Veh(const std::string& id, int dir, double x, double speed, bool opposite = false,
                        bool cav = false) {
  VehicleState v;
  v.id = id;
  v.dir = dir;
  v.x = x;
  v.speed = speed;
  v.opposite = opposite;
  v.cav = cav;
  return v;
}

inline Track TrackOf(const VehicleState& v, double time, std::vector<double> speeds = {}) {
  Track t;
  t.state = v;
  t.time = time;
  t.speeds = speeds.empty() ? std::vector<double>{v.speed} : speeds;
  return t;
}

// A situation with the ego at x = 100 in `lane` (CAV frame) and `ego_speed`, its front z m
// (front to front) behind an own-lane leader at `leader_speed`, the oncoming lane empty and known
// `sight` m ahead; the instance (horizon 20, Ts 0.5, paper defaults) holds the leader's row at
// constant speed. Road 2000 m.
inline Situation BehindLeader(double ego_speed, double leader_speed, double z, double sight,
                              int lane = formulation::kOwnLane) {
  Situation s;
  s.ego = Veh("ego", kForward, 100, ego_speed, lane == formulation::kOncomingLane, true);
  s.frame = Frame{kForward, 2000};
  s.oncoming_sight = s.fast_sight = sight;
  const VehicleState lead = Veh("lead", kForward, 100 + z, leader_speed);
  s.selected = {Selected{TrackOf(lead, 0), formulation::kOwnLane, 100 + z, z}};
  s.instance.horizon = 20;
  s.instance.ego = {100, ego_speed, lane, 5};
  formulation::Vehicle v;
  v.id = "lead";
  v.lane = formulation::kOwnLane;
  for (int j = 0; j <= 20; ++j) v.s.push_back(100 + z + leader_speed * 0.5 * j), v.v.push_back(leader_speed);
  s.instance.vehicles = {v};
  return s;
}

}  // namespace overtake::control::testing
