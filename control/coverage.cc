#include "control/coverage.h"

#include <algorithm>

namespace overtake::control {

std::vector<Coverage> SensorCoverage(const VehicleState& cav, const Scene& scene, const SensorSettings& sensor,
                                     double road_length, double time) {
  const Visibility vis = ComputeVisibility(cav, scene, sensor, road_length);
  const int lane = PhysicalLane(cav);
  auto stretch = [&](int l, double range) {
    const double far = cav.x + DirSign(cav.dir) * range;
    return Coverage{l, std::min(cav.x, far), std::max(cav.x, far), time};
  };
  return {stretch(lane, vis.leader_range), stretch(1 - lane, vis.adjacent_range)};
}

double OncomingSight(const VehicleState& ego, const std::vector<Coverage>& covers, double road_length, double now,
                     double unseen_speed) {
  const Frame frame{ego.dir, road_length};
  const int lane = 1 - ego.dir;  // the physical lane of the other direction
  // Covers as [near, far] in the ego's frame, aged at the far end.
  std::vector<std::pair<double, double>> spans;
  for (const Coverage& c : covers) {
    if (c.lane != lane) continue;
    double near = std::min(frame.S(c.from_x), frame.S(c.to_x));
    double far = std::max(frame.S(c.from_x), frame.S(c.to_x)) - unseen_speed * std::max(0.0, now - c.time);
    if (far > near) spans.emplace_back(near, far);
  }
  std::sort(spans.begin(), spans.end());
  const double start = frame.S(ego.x);
  double reach = start;
  for (const auto& [near, far] : spans)
    if (near <= reach + 1e-6) reach = std::max(reach, far);
  // Vehicles enter at the road end: a cover that reaches it ends there.
  return std::min(reach, road_length) - start;
}

}  // namespace overtake::control
