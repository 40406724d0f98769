// Hand-made scenes for the sim unit tests.
#pragma once

#include <string>

#include "control/scene.h"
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

}  // namespace overtake::control::testing
