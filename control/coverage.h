// What a CAV's sensors cover, as intervals of the road per physical lane, and how far ahead
// the oncoming lane is known to be free of vehicles nobody sees: the sight distance that
// decides whether an unseen oncoming vehicle could meet an overtake (candidate_problems.h).
#pragma once

#include <limits>
#include <vector>

#include "control/scene.h"
#include "control/sensing.h"

namespace overtake::control {

// A stretch [from_x, to_x] (from_x <= to_x) of a physical lane that a sensor covered at `time`.
struct Coverage {
  int lane = 0;
  double from_x = 0.0, to_x = 0.0;
  double time = 0.0;
};

// The sensor's cover (sensing.h): from its front, L_d along its current physical lane and
// L_v along the other one, in its direction of travel.
std::vector<Coverage> SensorCoverage(const VehicleState& cav, const Scene& scene, const SensorSettings& sensor,
                                     double road_length, double time);

// Sight distance of `ego` at `now` in its oncoming lane (physical lane 1 - dir): the length of
// the stretch ahead of its front, along its direction, covered without a hole by `covers`.
// A cover seen at t < now is shortened by unseen_speed (now - t) at its far end, for a vehicle
// that may have entered it since. A stretch that reaches the road end ends there: vehicles
// enter the road at its end (measured: a CAV passing 110 m before the end met a vehicle that
// entered there, and stood in the oncoming lane).
double OncomingSight(const VehicleState& ego, const std::vector<Coverage>& covers, double road_length, double now,
                     double unseen_speed);

inline constexpr double kUnlimitedSight = std::numeric_limits<double>::infinity();

}  // namespace overtake::control
