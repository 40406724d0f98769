#include "control/v2v.h"

#include <cmath>

#include "formulation/time_grid.h"

namespace overtake::control {

Track AgedTo(const Track& track, double now) {
  Track out = track;
  out.state.x += DirSign(track.state.dir) * track.state.speed * (now - track.time);
  return out;
}

std::vector<Track> MergeKnown(const std::string& ego_id, const std::vector<Track>& own,
                              const std::vector<Message>& received, double now) {
  std::map<std::string, Track> best;
  for (const Track& t : own)
    if (t.state.id != ego_id) best[t.state.id] = t;
  for (const Message& m : received) {
    for (const Track& t : m.tracks) {
      const std::string& id = t.state.id;
      if (id == ego_id) continue;
      auto it = best.find(id);
      if (it == best.end() || !formulation::AtOrBefore(t.time, it->second.time)) best[id] = t;
    }
  }
  std::vector<Track> out;
  out.reserve(best.size());
  for (const auto& [id, t] : best) out.push_back(AgedTo(t, now));
  return out;
}

void Channel::Broadcast(std::vector<Message> messages) {
  history_.push_back(std::move(messages));
  while (static_cast<int>(history_.size()) > settings_.delay_periods + 1) history_.pop_front();
}

std::vector<Message> Channel::Deliver(const std::string& receiver, double receiver_x) {
  std::vector<Message> out;
  if (static_cast<int>(history_.size()) < settings_.delay_periods + 1) return out;
  std::bernoulli_distribution lost(settings_.loss);
  for (const Message& m : history_.front()) {
    if (m.sender == receiver) continue;
    if (std::fabs(m.sender_x - receiver_x) > settings_.range) continue;
    if (counts_.Count(settings_.loss > 0 && lost(rng_))) continue;
    out.push_back(m);
  }
  return out;
}

}  // namespace overtake::control
