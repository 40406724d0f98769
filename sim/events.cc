#include "sim/events.h"

#include <algorithm>

namespace overtake::sim {

double GapToOncoming(const control::VehicleState& ego, const control::Scene& scene, double road_length) {
  const control::Frame f{ego.dir, road_length};
  const double s = f.S(ego.x);
  double gap = std::numeric_limits<double>::infinity();
  for (const control::VehicleState& p : scene) {
    if (p.dir == ego.dir || control::PhysicalLane(p) != control::PhysicalLane(ego)) continue;
    const double g = f.S(p.x) - s;
    if (g >= -p.length - ego.length) gap = std::min(gap, g);  // ahead (or overlapping)
  }
  return gap;
}

void EventDetector::Close(Attempt a, double time, const std::string& outcome) {
  a.end = time;
  a.outcome = outcome;
  const bool returned = outcome == "success" || outcome == "failed";
  a.ended_by = !returned ? "" : a.ended_by.empty() ? "sumo" : a.ended_by;
  done_.push_back(std::move(a));
}

void EventDetector::Update(double time, const control::Scene& scene) {
  std::map<std::string, const control::VehicleState*> by_id;
  for (const control::VehicleState& v : scene) by_id[v.id] = &v;
  // Attempts whose CAV left the road.
  for (auto it = open_.begin(); it != open_.end();) {
    if (!by_id.count(it->first)) {
      Close(std::move(it->second), time, "left");
      it = open_.erase(it);
    } else {
      ++it;
    }
  }
  for (const control::VehicleState& v : scene) {
    if (!v.cav) continue;
    const control::Frame f{v.dir, road_length_};
    auto it = open_.find(v.id);
    if (v.opposite && it == open_.end()) {
      Attempt a;
      a.cav = v.id;
      a.dir = v.dir;
      a.start = time;
      a.start_s = f.S(v.x);
      // Ahead at the start: same-direction vehicles in the own (original) lane with a front
      // ahead of the CAV's front, measured at the step it entered the oncoming lane.
      for (const control::VehicleState& p : scene)
        if (p.id != v.id && p.dir == v.dir && !p.opposite && f.S(p.x) > f.S(v.x)) a.ahead_at_start.insert(p.id);
      a.min_gap_oncoming = GapToOncoming(v, scene, road_length_);
      open_.emplace(v.id, std::move(a));
    } else if (v.opposite) {
      it->second.min_gap_oncoming = std::min(it->second.min_gap_oncoming, GapToOncoming(v, scene, road_length_));
    } else if (it != open_.end()) {
      Attempt a = std::move(it->second);
      open_.erase(it);
      a.end_s = f.S(v.x);
      for (const std::string& id : a.ahead_at_start) {
        auto p = by_id.find(id);
        if (p != by_id.end() && f.S(p->second->x) < f.S(v.x)) ++a.passed;
      }
      a.success = a.passed > 0;
      const std::string outcome = a.success ? "success" : "failed";
      Close(std::move(a), time, outcome);
    }
  }
  for (auto& [id, a] : open_) a.end_s = control::Frame{a.dir, road_length_}.S(by_id[id]->x);
}

void EventDetector::NoteReturnCommand(const std::string& cav, bool by_fallback) {
  auto it = open_.find(cav);
  if (it != open_.end()) it->second.ended_by = by_fallback ? "fallback" : "plan";
}

void EventDetector::Finish(double time) {
  for (auto& [id, a] : open_) Close(std::move(a), time, "unfinished");
  open_.clear();
}

std::vector<Attempt> EventDetector::TakeClosed() {
  std::vector<Attempt> out(done_.begin() + taken_, done_.end());
  taken_ = done_.size();
  return out;
}

}  // namespace overtake::sim
