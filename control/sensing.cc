#include "control/sensing.h"

#include <algorithm>
#include <limits>

namespace overtake::control {
namespace {

struct Seen {
  int index;
  double z;
  bool same_lane;
};

std::vector<Seen> Relative(const VehicleState& ego, const Scene& scene, double road_length) {
  const Frame frame{ego.dir, road_length};
  const double s_ego = frame.S(ego.x);
  const int lane = PhysicalLane(ego);
  std::vector<Seen> out;
  for (int i = 0; i < static_cast<int>(scene.size()); ++i) {
    const VehicleState& p = scene[i];
    if (p.id == ego.id) continue;
    out.push_back({i, frame.Reference(p) - s_ego, PhysicalLane(p) == lane});
  }
  return out;
}

}  // namespace

Visibility ComputeVisibility(const VehicleState& ego, const Scene& scene, const SensorSettings& s,
                             double road_length) {
  Visibility vis;
  vis.leader_range = s.range;
  for (const Seen& r : Relative(ego, scene, road_length))
    if (r.same_lane && r.z > 0) vis.leader_range = std::min(vis.leader_range, r.z);
  vis.adjacent_range = std::min(s.range, vis.leader_range * s.lane_width / s.half_width);
  return vis;
}

std::vector<int> ObservedSet(const VehicleState& ego, const Scene& scene, const SensorSettings& s,
                             double road_length) {
  const Visibility vis = ComputeVisibility(ego, scene, s, road_length);
  std::vector<Seen> own, adjacent;
  const Seen* follower = nullptr;
  const Seen* side_follower = nullptr;
  const std::vector<Seen> all = Relative(ego, scene, road_length);
  for (const Seen& r : all) {
    if (r.same_lane) {
      if (r.z >= 0 && r.z <= vis.leader_range) own.push_back(r);
      if (r.z < 0 && r.z >= -s.range && (!follower || r.z > follower->z)) follower = &r;
    } else if (r.z >= 0 && r.z <= vis.adjacent_range) {
      adjacent.push_back(r);
    } else if (s.adjacent_follower && r.z < 0 && r.z >= -s.range && (!side_follower || r.z > side_follower->z)) {
      side_follower = &r;
    }
  }
  auto nearer = [](const Seen& a, const Seen& b) { return a.z != b.z ? a.z < b.z : a.index < b.index; };
  std::sort(own.begin(), own.end(), nearer);
  std::sort(adjacent.begin(), adjacent.end(), nearer);
  std::vector<int> out;
  for (const Seen& r : own) out.push_back(r.index);
  if (follower) out.push_back(follower->index);
  if (side_follower) out.push_back(side_follower->index);
  for (const Seen& r : adjacent) out.push_back(r.index);
  if (static_cast<int>(out.size()) > s.max_observed) out.resize(s.max_observed);
  return out;
}

}  // namespace overtake::control
