// What a CAV's sensors cover, as intervals of the road per physical lane, and how far ahead
// the oncoming lane is known to be free of vehicles nobody knows: the sight distance that
// decides whether an unseen oncoming vehicle could meet an overtake (candidate_problems.h).
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "control/scene.h"
#include "control/sensing.h"
#include "control/tracks.h"

namespace overtake::control {

// A stretch [from_x, to_x] (from_x <= to_x) of a physical lane that a sensor covered at `time`.
struct Coverage {
  int lane = 0;
  double from_x = 0.0, to_x = 0.0;
  double time = 0.0;
  // A remembered empty part (WithoutBodies): the vehicles whose bodies bound it at from_x and at
  // to_x when it was seen ("" for none). While such a vehicle is known, the stretch it left
  // since is empty too (it was its body, and the part beyond it is entered only at its far end).
  std::string from_id{}, to_id{};
};

// The sensor's cover (sensing.h), cut at the nearest vehicle in it that the observed set
// leaves out (at most max_observed are reported). Forward, from its front in its direction of travel: L_d
// along its current physical lane and L_v along the other one. With `rear` (beyond the
// paper; cav.rear_covers), also backward, by the same occlusion model mirrored at its
// follower: R_d = min(|z_f|, L_s) along its current lane, where z_f < 0 is the follower's z
// (the follower is sensed, so the stretch up to it is empty), and R_v = min(R_d L_w / L_c,
// L_s) along the other lane (the follower hides the other lane beyond that angle).
std::vector<Coverage> SensorCoverage(const VehicleState& cav, const Scene& scene, const SensorSettings& sensor,
                                     double road_length, double time, bool rear = false);

// Sight distance of `ego` at `now` in its oncoming lane (physical lane 1 - dir): the length of
// the stretch ahead of its front, along its direction, known without a hole. Known are the
// stretches of `covers`, a cover seen at t < now shortened by unseen_speed (now - t) at its far
// end (for a vehicle that may have entered it since), and the bodies of the `known` vehicles
// in that lane (tracks aged to now: what stands there is known, so the chain of covers goes on
// through it). A stretch that reaches the road end ends there: vehicles enter the road at its
// end (measured: a CAV passing 110 m before the end met a vehicle that entered there, and
// stood in the oncoming lane).
// A remembered empty part (Coverage::from_id, to_id) bounded at its near end by a vehicle known
// now reaches on to that vehicle (the stretch it left was its body). With `lane_order` (no
// vehicle overtakes the one ahead of it in the lane unseen: cav.unseen_behind_known), one
// bounded at its far end by a vehicle known now reaches that vehicle's body however old it is:
// only that vehicle could have entered it from there. In the ego's own lane (LaneSight with
// lane = ego.dir) vehicles move away from the ego, so the ends swap roles: a part is aged at its
// near end, in lane order it ends at the front of the known vehicle behind it, and it reaches on
// to the rear of the known vehicle ahead of it.
double OncomingSight(const VehicleState& ego, const std::vector<Coverage>& covers, const std::vector<Track>& known,
                     double road_length, double now, double unseen_speed, bool lane_order = false);

// The same chain in physical lane `lane` (OncomingSight is lane 1 - ego.dir). In the ego's own
// lane (lane ego.dir) it tells how far ahead the return gaps of a pass are known.
double LaneSight(const VehicleState& ego, int lane, const std::vector<Coverage>& covers, const std::vector<Track>& known,
                 double road_length, double now, double unseen_speed, bool lane_order = false);

// The covers of `covers` in physical lane `lane`, overlapping ones merged into one stretch that
// keeps the oldest time of its parts (a merged stretch is aged as its oldest part).
std::vector<Coverage> MergeCovers(const std::vector<Coverage>& covers, int lane);

// `covers` less the bodies [rear, front] of the `known` vehicles in their lanes: the empty parts.
std::vector<Coverage> WithoutBodies(const std::vector<Coverage>& covers, const std::vector<Track>& known);

// How far from `start` the stretches [near, far] (in one frame) reach without a hole, up to the
// road end: the chain both the sight and the CAV-known reach (relay.h) are made of.
double ChainReach(std::vector<std::pair<double, double>> spans, double start, double road_length);

inline constexpr double kUnlimitedSight = std::numeric_limits<double>::infinity();

}  // namespace overtake::control
