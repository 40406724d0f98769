#include "control/perception.h"

#include <algorithm>
#include <cmath>

#include "control/relay.h"
#include "formulation/time_grid.h"

namespace overtake::control {

void ApplyIntents(std::vector<Track>& known, const std::map<std::string, bool>& opposite_intent) {
  for (Track& t : known) {
    auto it = opposite_intent.find(t.state.id);
    if (it != opposite_intent.end()) t.state.opposite = it->second;
  }
}

std::vector<int> DecisionOrder(const Scene& scene, double road_length) {
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(scene.size()); ++i)
    if (scene[i].cav) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const double sa = Frame{scene[a].dir, road_length}.S(scene[a].x);
    const double sb = Frame{scene[b].dir, road_length}.S(scene[b].x);
    return sa != sb ? sa > sb : scene[a].id < scene[b].id;
  });
  return order;
}

namespace {

ChannelSettings MakeChannel(const CavSettings& s, double period) {
  ChannelSettings c;
  c.range = s.comm_range;
  c.delay_periods = static_cast<int>(formulation::WholePeriods(s.v2v_delay, period));
  c.loss = s.v2v_loss;
  return c;
}

}  // namespace

Perception::Perception(const CavSettings& settings, double road_length, double lane_width, double period,
                       std::uint64_t seed)
    : settings_(settings),
      road_length_(road_length),
      period_(period),
      channel_(MakeChannel(settings, period), seed),
      plans_(MakeChannel(settings, period), period, seed ^ 0xA5A5A5A5A5A5A5A5ULL) {
  sensor_.range = settings.sensor_range;
  sensor_.lane_width = lane_width;
  sensor_.half_width = settings.half_width;
  sensor_.max_observed = settings.max_observed;
  sensor_.adjacent_follower = settings.sense_adjacent_follower;
}

void Perception::Sense(double time, const Scene& scene) {
  const int memory = settings_.memory;
  if (settings_.mode == Mode::kGlobal) {
    for (const VehicleState& v : scene) global_.Observe(time, v, memory);
    global_.Expire(time, 0.0);
    return;
  }
  std::vector<Message> messages;
  for (const VehicleState& cav : scene) {
    if (!cav.cav) continue;
    TrackStore& store = stores_[cav.id];
    for (int i : ObservedSet(cav, scene, sensor_, road_length_)) store.Observe(time, scene[i], memory);
    store.Expire(time, settings_.track_timeout);
    coverage_[cav.id] = SensorCoverage(cav, scene, sensor_, road_length_, time, settings_.rear_covers);
    if (settings_.mode == Mode::kCooperative) {
      Message m;
      m.sender = cav.id;
      m.time = time;
      m.sender_x = cav.x;
      m.tracks = store.ObservedAt(time);
      // The sender knows its own state exactly; its memory is its own speed history.
      self_.Observe(time, cav, memory);
      m.tracks.push_back(self_.tracks().at(cav.id));
      m.coverage = coverage_[cav.id];
      // Relaying: what it received in the previous period (relay.h).
      auto at = last_received_at_.find(cav.id);
      if (settings_.relay_hops > 0 && at != last_received_at_.end()) {
        m.relays_last_period = formulation::WholePeriods(time - at->second, period_) == 1;
        m.relayed = ToRelay(last_received_[cav.id], settings_.relay_hops);
      }
      messages.push_back(std::move(m));
    }
  }
  if (settings_.mode == Mode::kCooperative) {
    self_.Expire(time, 0.0);
    channel_.Broadcast(std::move(messages));
  }
}

Perception::Knowledge Perception::Know(const VehicleState& cav, double time) {
  Knowledge k;
  if (settings_.SharesPlans()) {
    k.plans = plans_.Deliver(cav.id, cav.x, time, settings_.plan_max_age);
    k.own_claim = plans_.ClaimOf(cav.id);
  }
  if (settings_.mode == Mode::kGlobal) {
    for (const auto& [id, t] : global_.tracks())
      if (id != cav.id) k.tracks.push_back(t);
    // Everything on the road is known; what enters at the road end is not, yet.
    k.oncoming_sight = k.fast_sight = Frame{cav.dir, road_length_}.ToRoadEnd(cav.x);
    return k;  // (own_lane_sight stays unlimited: every vehicle is known)
  }
  // Own tracks: observed now, or remembered through an occlusion of at most track_timeout.
  std::vector<Track> own;
  for (const auto& [id, t] : stores_[cav.id].tracks()) own.push_back(t);
  std::vector<Coverage> covers = coverage_[cav.id];
  std::vector<Message> delivered, received;
  if (settings_.mode == Mode::kCooperative) {
    delivered = channel_.Deliver(cav.id, cav.x);
    received = Flatten(delivered, cav.id);
    last_received_[cav.id] = received;
    last_received_at_[cav.id] = time;
  }
  for (const Message& m : received) covers.insert(covers.end(), m.coverage.begin(), m.coverage.end());
  k.tracks = MergeKnown(cav.id, own, received, time);
  const std::vector<Coverage>& memory = Remember(cav, covers, k.tracks, time);
  if (settings_.known_return_gap) {
    // This period's covers of the own lane and, with cav.own_lane_memory, its remembered empty parts.
    std::vector<Coverage> own_lane = covers;
    own_lane.insert(own_lane.end(), memory.begin(), memory.end());
    k.own_lane_sight = LaneSight(cav, cav.dir, own_lane, k.tracks, road_length_, time, settings_.unseen_speed,
                                 settings_.unseen_behind_known);
  }
  const double hdv_speed = settings_.UnseenHdvSpeed();
  const bool order = settings_.unseen_behind_known;
  k.oncoming_sight = OncomingSight(cav, memory, k.tracks, road_length_, time, hdv_speed, order);
  k.fast_sight = OncomingSight(cav, memory, k.tracks, road_length_, time, settings_.unseen_speed, order);
  // Every CAV within range broadcasts itself each period: on links that neither lose nor delay,
  // an unknown vehicle nearer than comm_range is an HDV (up to the road end, where CAVs enter).
  const bool perfect_links = settings_.mode == Mode::kCooperative && settings_.v2v_loss == 0 && settings_.v2v_delay == 0;
  if (perfect_links && hdv_speed < settings_.unseen_speed) {
    // Without relays the known stretch is the ego's own range: CavKnownReach with no senders.
    const double known = CavKnownReach(cav, settings_.relay_hops > 0 ? delivered : std::vector<Message>{},
                                       settings_.comm_range, settings_.unseen_speed, period_, road_length_);
    k.fast_sight = std::max(k.fast_sight, known);
  }
  return k;
}

const std::vector<Coverage>& Perception::Remember(const VehicleState& cav, const std::vector<Coverage>& covers,
                                                  const std::vector<Track>& known, double time) {
  std::vector<Coverage>& memory = remembered_[cav.id];
  auto at = remembered_at_.find(cav.id);
  if (at == remembered_at_.end() || at->second < time) {
    // Its oncoming lane; with cav.own_lane_memory (and a known return gap) its own lane too.
    std::vector<int> lanes{1 - cav.dir};
    if (settings_.known_return_gap && settings_.own_lane_memory) lanes.push_back(cav.dir);
    for (int lane : lanes)
      for (const Coverage& c : WithoutBodies(MergeCovers(covers, lane), known)) memory.push_back(c);
    remembered_at_[cav.id] = time;
  }
  // Forget what is older than the memory, and oncoming-lane parts aged away at the unseen HDVs' speed.
  const double speed = settings_.UnseenHdvSpeed();
  const double memory_s = settings_.cover_memory;
  memory.erase(std::remove_if(memory.begin(), memory.end(),
                              [&](const Coverage& c) {
                                return !formulation::AtOrBefore(time - c.time, memory_s) ||
                                       (c.lane != cav.dir && c.to_x - c.from_x <= speed * std::max(0.0, time - c.time));
                              }),
               memory.end());
  return memory;
}

}  // namespace overtake::control
