#include "control/coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace overtake::control {
namespace {

// A vehicle's body [near, far] in `frame`.
std::pair<double, double> BodySpan(const Frame& frame, const VehicleState& v) {
  const double a = frame.S(v.x), b = frame.S(RearX(v));
  return {std::min(a, b), std::max(a, b)};
}

// Distance |z_f| from the CAV's front back to its follower's front in its current lane
// (front-to-front, as L_d is to the leader), or L_s when none is within range.
double RearRange(const VehicleState& cav, const Scene& scene, double range, double road_length) {
  const Frame frame{cav.dir, road_length};
  const int lane = PhysicalLane(cav);
  double r = range;
  for (const VehicleState& p : scene) {
    if (p.id == cav.id || PhysicalLane(p) != lane) continue;
    const double z = frame.Reference(p) - frame.S(cav.x);
    if (z < 0) r = std::min(r, -z);
  }
  return r;
}

}  // namespace

std::vector<Coverage> SensorCoverage(const VehicleState& cav, const Scene& scene, const SensorSettings& sensor,
                                     double road_length, double time, bool rear) {
  const Visibility vis = ComputeVisibility(cav, scene, sensor, road_length);
  const int lane = PhysicalLane(cav);
  const Frame frame{cav.dir, road_length};
  const double s = frame.S(cav.x);
  // A cover ends where the sensor saw a vehicle it does not report (the observed set holds at
  // most max_observed): what it reports is all that is known in a cover.
  std::vector<bool> reported(scene.size(), false);
  for (int i : ObservedSet(cav, scene, sensor, road_length)) reported[i] = true;
  auto unreported_at = [&](int l, double sign) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < scene.size(); ++i) {
      const VehicleState& p = scene[i];
      if (reported[i] || p.id == cav.id || PhysicalLane(p) != l) continue;
      const auto [lo, hi] = BodySpan(frame, p);
      // Its body from the front along `sign`: [near, far] = sign > 0 ? [lo - s, hi - s] : [s - hi, s - lo].
      const double near = sign > 0 ? lo - s : s - hi, far = sign > 0 ? hi - s : s - lo;
      if (far >= 0) d = std::min(d, std::max(0.0, near));
    }
    return d;
  };
  // `range` metres from the front, forward (sign +1) or backward (sign -1) along the CAV's
  // direction, cut at the nearest vehicle it saw there and does not report.
  auto stretch = [&](int l, double range, double sign) {
    const double far = cav.x + sign * DirSign(cav.dir) * std::min(range, unreported_at(l, sign));
    return Coverage{l, std::min(cav.x, far), std::max(cav.x, far), time};
  };
  std::vector<Coverage> out{stretch(lane, vis.leader_range, 1), stretch(1 - lane, vis.adjacent_range, 1)};
  if (rear) {
    const double behind = RearRange(cav, scene, sensor.range, road_length);
    out.push_back(stretch(lane, behind, -1));
    out.push_back(stretch(1 - lane, std::min(sensor.range, behind * sensor.lane_width / sensor.half_width), -1));
  }
  return out;
}

std::vector<Coverage> MergeCovers(const std::vector<Coverage>& covers, int lane) {
  std::vector<Coverage> in;
  for (const Coverage& c : covers)
    if (c.lane == lane) in.push_back(c);
  std::sort(in.begin(), in.end(), [](const Coverage& a, const Coverage& b) { return a.from_x < b.from_x; });
  std::vector<Coverage> out;
  for (const Coverage& c : in) {
    if (!out.empty() && c.from_x <= out.back().to_x) {
      out.back().to_x = std::max(out.back().to_x, c.to_x);
      out.back().time = std::min(out.back().time, c.time);
    } else {
      out.push_back(c);
    }
  }
  return out;
}

std::vector<Coverage> WithoutBodies(const std::vector<Coverage>& covers, const std::vector<Track>& known) {
  std::vector<Coverage> out = covers;
  for (const Track& t : known) {
    const double lo = std::min(t.state.x, RearX(t.state)), hi = std::max(t.state.x, RearX(t.state));
    std::vector<Coverage> next;
    for (const Coverage& c : out) {
      if (c.lane != PhysicalLane(t.state) || hi <= c.from_x || lo >= c.to_x) {
        next.push_back(c);
        continue;
      }
      if (lo > c.from_x) next.push_back(Coverage{c.lane, c.from_x, lo, c.time, c.from_id, t.state.id});
      if (hi < c.to_x) next.push_back(Coverage{c.lane, hi, c.to_x, c.time, t.state.id, c.to_id});
    }
    out = std::move(next);
  }
  return out;
}

double OncomingSight(const VehicleState& ego, const std::vector<Coverage>& covers, const std::vector<Track>& known,
                     double road_length, double now, double unseen_speed, bool lane_order) {
  return LaneSight(ego, 1 - ego.dir, covers, known, road_length, now, unseen_speed, lane_order);
}

double LaneSight(const VehicleState& ego, int lane, const std::vector<Coverage>& covers, const std::vector<Track>& known,
                 double road_length, double now, double unseen_speed, bool lane_order) {
  const Frame frame{ego.dir, road_length};
  // Known stretches as [near, far] in the ego's frame: aged covers, and bodies.
  std::vector<std::pair<double, double>> spans;
  // The body [near, far] in the ego's frame, now, of the vehicle `id` that bounded a remembered
  // part, when it is known and travels in the lane's own direction.
  const int lane_dir = lane;  // physical lane l is the lane of direction l
  // In the oncoming lane vehicles come towards the ego: an unknown one enters a part at its far
  // end; in the own lane they move away: it enters at the near end, from behind.
  const bool oncoming = lane_dir != ego.dir;
  auto bound_body = [&](const std::string& id) -> std::optional<std::pair<double, double>> {
    if (id.empty()) return std::nullopt;
    for (const Track& t : known)
      if (t.state.id == id && t.state.dir == lane_dir && PhysicalLane(t.state) == lane) return BodySpan(frame, t.state);
    return std::nullopt;
  };
  for (const Coverage& c : covers) {
    if (c.lane != lane) continue;
    const bool from_is_near = frame.S(c.from_x) <= frame.S(c.to_x);
    const double aged = unseen_speed * std::max(0.0, now - c.time);
    double near = std::min(frame.S(c.from_x), frame.S(c.to_x));
    double far = std::max(frame.S(c.from_x), frame.S(c.to_x));
    const auto near_body = bound_body(from_is_near ? c.from_id : c.to_id);
    const auto far_body = bound_body(from_is_near ? c.to_id : c.from_id);
    if (oncoming) {
      far -= aged;
      if (near_body) near = std::min(near, near_body->second);  // the stretch it left was its body
      if (far_body && lane_order) far = std::max(far, far_body->first);
    } else {
      // The vehicle behind a part moves into it; in lane order nothing else can.
      near = near_body && lane_order ? std::max(near, near_body->second) : near + aged;
      if (far_body) far = std::max(far, far_body->first);  // the stretch the one ahead left
    }
    if (far > near) spans.emplace_back(near, far);
  }
  for (const Track& t : known)
    if (PhysicalLane(t.state) == lane && t.state.id != ego.id) spans.push_back(BodySpan(frame, t.state));
  return ChainReach(std::move(spans), frame.S(ego.x), road_length);
}

double ChainReach(std::vector<std::pair<double, double>> spans, double start, double road_length) {
  std::sort(spans.begin(), spans.end());
  double reach = start;
  for (const auto& [near, far] : spans)
    if (near <= reach + 1e-6) reach = std::max(reach, far);
  // Vehicles enter at the road end: a chain that reaches it ends there.
  return std::min(reach, road_length) - start;
}

}  // namespace overtake::control
