#include "control/tracks.h"

#include "formulation/time_grid.h"

namespace overtake::control {

void TrackStore::Observe(double time, const VehicleState& v, int memory) {
  Track& t = tracks_[v.id];
  t.state = v;
  t.time = time;
  t.speeds.push_back(v.speed);
  if (static_cast<int>(t.speeds.size()) > memory) t.speeds.erase(t.speeds.begin(), t.speeds.end() - memory);
}

void TrackStore::Expire(double now, double timeout) {
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    if (!formulation::AtOrBefore(now - it->second.time, timeout)) it = tracks_.erase(it);
    else ++it;
  }
}

std::vector<Track> TrackStore::ObservedAt(double time) const {
  std::vector<Track> out;
  for (const auto& [id, t] : tracks_)
    if (formulation::AtOrBefore(time, t.time)) out.push_back(t);
  return out;
}

}  // namespace overtake::control
