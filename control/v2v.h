// V2V sharing of tracks between CAVs (paper: C_i(k)), with optional delay and loss.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "control/coverage.h"
#include "control/tracks.h"

namespace overtake::control {

// What one CAV broadcasts in one controller period: its own state and its observed tracks.
struct Message {
  std::string sender;
  double time = 0.0;      // when it was sent (its tracks' observation time), s
  double sender_x = 0.0;  // sender's front bumper on the global axis, m
  std::vector<Track> tracks;
  std::vector<Coverage> coverage{};  // what its sensors covered (beyond the paper: for sight distances)
  // Relaying (beyond the paper; cav.relay_hops, relay.h): how many hops this message has
  // travelled, whether its sender received every message within range in the previous period
  // (it sensed and decided then), and the messages of that period it forwards.
  int hops = 0;
  bool relays_last_period = false;
  std::vector<Message> relayed{};
};

// A track as seen at `now`: a track observed at t < now is moved along its direction
// of travel at its last speed, x(now) = x(t) + DirSign(dir) v (now - t).
Track AgedTo(const Track& track, double now);

// The ego's known set O_i(k) ∪ C_i(k): its own tracks plus the tracks of the received
// messages, every one aged to `now`; the ego itself is left out. On a conflict (one vehicle
// in several sources) the newest observation wins; at equal times its own observation wins,
// then the message that came first in `received`. (Its own tracks include ones remembered
// through a short occlusion, observed before `now`: a fresher V2V observation beats those.)
std::vector<Track> MergeKnown(const std::string& ego_id, const std::vector<Track>& own,
                              const std::vector<Message>& received, double now);

struct ChannelSettings {
  double range = 300.0;  // communication range, m (|x_sender - x_receiver| <= range)
  int delay_periods = 0; // messages arrive this many controller periods late
  double loss = 0.0;     // each (sender, receiver, period) message is lost with this probability
};

// What a link delivered: messages within range that arrived (each delay_periods periods
// late) and ones lost on the way.
struct LinkCounts {
  long delivered = 0;
  long lost = 0;
  // Counts one message within range, lost or delivered; returns `was_lost`.
  bool Count(bool was_lost) {
    ++(was_lost ? lost : delivered);
    return was_lost;
  }
};

// The broadcast medium: every period each CAV sends one Message; a receiver gets the
// messages sent `delay_periods` periods ago by CAVs within range (at send time) of its
// current position, minus the lost ones. Deterministic for a given seed.
class Channel {
 public:
  Channel(ChannelSettings settings, std::uint64_t seed) : settings_(settings), rng_(seed) {}
  // Starts a new period with the messages sent in it.
  void Broadcast(std::vector<Message> messages);
  // Messages delivered to `receiver` (at `receiver_x`) in the current period, by sender id.
  std::vector<Message> Deliver(const std::string& receiver, double receiver_x);
  const LinkCounts& counts() const { return counts_; }

 private:
  ChannelSettings settings_;
  std::mt19937_64 rng_;
  LinkCounts counts_;
  std::deque<std::vector<Message>> history_;  // newest last
};

}  // namespace overtake::control
