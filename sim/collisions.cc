#include "sim/collisions.h"

#include <algorithm>
#include <unordered_map>

namespace overtake::sim {

std::string Collision::Involved() const {
  if (a_cav && b_cav) return "cav-cav";
  if (a_cav || b_cav) return "cav-hdv";
  return "hdv-hdv";
}

namespace {

struct Body {
  const control::VehicleState* v;
  double lo, hi;
  double center() const { return (lo + hi) / 2; }
};

Collision Make(double time, const control::VehicleState& p, const control::VehicleState& q, const std::string& type) {
  Collision c;
  c.time = time;
  const bool swap = q.id < p.id;
  const control::VehicleState& a = swap ? q : p;
  const control::VehicleState& b = swap ? p : q;
  c.a = a.id;
  c.b = b.id;
  c.a_cav = a.cav;
  c.b_cav = b.cav;
  c.source = "geometric";
  c.type = type;
  return c;
}

}  // namespace

std::vector<Collision> GeometricCollisions(double time, const control::Scene& previous, const control::Scene& current) {
  std::vector<Collision> out;
  std::unordered_map<std::string, std::pair<int, double>> before;  // id -> (lane, center)
  for (const control::VehicleState& v : previous) before[v.id] = {control::PhysicalLane(v), (v.x + control::RearX(v)) / 2};
  for (int lane = 0; lane < 2; ++lane) {
    std::vector<Body> bodies;
    for (const control::VehicleState& v : current)
      if (control::PhysicalLane(v) == lane) bodies.push_back({&v, std::min(v.x, control::RearX(v)), std::max(v.x, control::RearX(v))});
    std::sort(bodies.begin(), bodies.end(), [](const Body& a, const Body& b) { return a.lo < b.lo; });
    for (size_t i = 0; i < bodies.size(); ++i) {
      // Every later body starting before this one ends overlaps it.
      for (size_t j = i + 1; j < bodies.size() && bodies[j].lo < bodies[i].hi; ++j)
        out.push_back(Make(time, *bodies[i].v, *bodies[j].v, "overlap"));
      if (i + 1 < bodies.size() && bodies[i + 1].lo >= bodies[i].hi) {
        const Body& a = bodies[i];
        const Body& b = bodies[i + 1];
        auto pa = before.find(a.v->id), pb = before.find(b.v->id);
        if (pa != before.end() && pb != before.end() && pa->second.first == lane && pb->second.first == lane &&
            pa->second.second > pb->second.second)
          out.push_back(Make(time, *a.v, *b.v, "crossed"));
      }
    }
  }
  return out;
}

bool CollisionLog::Add(Collision c) {
  if (!seen_.insert({c.a, c.b}).second) return false;
  all_.push_back(std::move(c));
  return true;
}

}  // namespace overtake::sim
