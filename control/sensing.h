// CAV on-board sensing with the paper's improved sensor occlusion model.
#pragma once

#include <vector>

#include "control/scene.h"

namespace overtake::control {

struct SensorSettings {
  double range = 150.0;       // L_s, m
  double lane_width = 3.2;    // L_w, m
  double half_width = 0.9;    // L_c, half a vehicle width, m
  int max_observed = 5;       // at most this many vehicles
  bool adjacent_follower = true;  // also the nearest vehicle behind in the other lane (beyond the paper)
};

struct Visibility {
  double leader_range = 0.0;    // L_d = min(z of the leader in the current lane, L_s)
  double adjacent_range = 0.0;  // L_v = min(L_d L_w / L_c, L_s)
};

// With z_p = ŝp - s_i in the ego's frame (Frame::Reference, so z of a leader is its
// front-to-front distance):
//   L_d = min({z_p : p in the ego's current lane, z_p > 0} ∪ {L_s})
//   L_v = L_d L_w / L_c, capped at L_s (the sensor sees no farther than its range)
Visibility ComputeVisibility(const VehicleState& ego, const Scene& scene, const SensorSettings& s,
                             double road_length);

// Indices into `scene` of the observed set O_i = O_i^0 ∪ O_i^1 plus the nearest follower:
//   O^0 = {p in current lane : 0 <= z_p <= L_d},  O^1 = {p in the other lane : 0 <= z_p <= L_v},
//   follower = argmax {z_p : p in current lane, -L_s <= z_p < 0},
// and, with adjacent_follower (beyond the paper), the nearest vehicle behind in the other
// lane: the vehicle just passed, which a CAV must see to return to its lane safely.
// At most max_observed, in this order: current-lane leaders, follower, other-lane
// follower, then the adjacent-lane ones nearest first.
std::vector<int> ObservedSet(const VehicleState& ego, const Scene& scene, const SensorSettings& s,
                             double road_length);

}  // namespace overtake::control
