// What each CAV knows at a controller period, by mode:
//   single:      O_i(k), its own sensors (occlusion model) only;
//   cooperative: O_i(k) ∪ C_i(k), plus the tracks of CAVs within communication range;
//   global:      every vehicle on the road, no occlusion (the paper's upper reference).
// Every CAV keeps its own velocity memory per tracked vehicle (TrackStore).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "control/scene.h"
#include "control/sensing.h"
#include "control/shared_plans.h"
#include "control/settings.h"
#include "control/tracks.h"
#include "control/v2v.h"

namespace overtake::control {

// Lane-change intent (a turn signal, seen by whoever sees the vehicle): CAVs decide one after
// another within a period, most advanced first, and a CAV that already commanded a lane change
// in this period is known in its new lane to the CAVs deciding after it. Without it, two CAVs
// that decide at the same instant both switch lanes and meet again (docs/decisions/sim.md).
void ApplyIntents(std::vector<Track>& known, const std::map<std::string, bool>& opposite_intent);

// Order in which the CAVs of `scene` decide: by position along their own direction of
// travel, most advanced first (ties by id). Returns indices into `scene`.
std::vector<int> DecisionOrder(const Scene& scene, double road_length);

class Perception {
 public:
  // `road_length` and `lane_width` are the road's (m), `period` the controller period Ts (s):
  // a V2V delay is counted in whole periods.
  Perception(const CavSettings& settings, double road_length, double lane_width, double period, std::uint64_t seed);
  // Senses at `time`: each CAV updates its tracks from its observed set (global mode: one
  // store of every vehicle); in cooperative mode each CAV then broadcasts its state and tracks.
  void Sense(double time, const Scene& scene);
  // What `cav` knows at `time` (the time of the last Sense): the known vehicles aged to
  // `time`, and its sight distance in the oncoming lane (coverage.h) from its own sensors
  // and, in cooperative mode, the covers of the messages it received (global: the whole road,
  // up to its end, where unseen vehicles enter).
  // With plan sharing (CavSettings::SharesPlans), also the usable plans received, by sender,
  // shifted to `time`, and the right-of-way claim of the CAV's own last plan.
  struct Knowledge {
    std::vector<Track> tracks;
    // The stretch ahead in the oncoming lane free of unknown HDVs (covers aged at
    // cav.unseen_hdv_speed), and the one free of unknown vehicles faster than that, CAVs (covers
    // aged at cav.unseen_speed; in cooperative mode on perfect links at least cav.comm_range,
    // within which every CAV is known by its own broadcast), m; coverage.h.
    double oncoming_sight = kUnlimitedSight;
    double fast_sight = kUnlimitedSight;
    // cav.known_return_gap: how far ahead its own lane is known (this period's covers and the
    // known vehicles), m: a pass returns only into a known gap.
    double own_lane_sight = kUnlimitedSight;
    std::map<std::string, SharedPlan> plans;
    double own_claim = kNoClaim;
  };
  Knowledge Know(const VehicleState& cav, double time);
  std::vector<Track> Known(const VehicleState& cav, double time) { return Know(cav, time).tracks; }
  // Broadcasts the plan `cav` applies (a retraction when it applies none); no-op without plan sharing.
  void SharePlan(SharedPlan plan) {
    if (settings_.SharesPlans()) plans_.Post(std::move(plan));
  }
  void Forget(const std::string& cav) {
    stores_.erase(cav);
    coverage_.erase(cav);
    remembered_.erase(cav);
    remembered_at_.erase(cav);
    last_received_.erase(cav);
    last_received_at_.erase(cav);
    plans_.Forget(cav);
  }
  // What the V2V links delivered and lost so far: track messages, plan messages.
  const LinkCounts& track_links() const { return channel_.counts(); }
  const LinkCounts& plan_links() const { return plans_.counts(); }
  const TrackStore* Store(const std::string& cav) const {
    auto it = stores_.find(cav);
    return it == stores_.end() ? nullptr : &it->second;
  }

 private:
  CavSettings settings_;
  double road_length_;
  double period_;
  SensorSettings sensor_;
  Channel channel_;
  PlanChannel plans_;  // its own random stream: sharing plans leaves the track losses as they were
  std::map<std::string, TrackStore> stores_;
  std::map<std::string, std::vector<Coverage>> coverage_;  // each CAV's own covers at the last Sense
  // Each CAV's remembered covers of its oncoming lane (own and received, merged per period,
  // cav.cover_memory), and the time they were last added.
  std::map<std::string, std::vector<Coverage>> remembered_;
  std::map<std::string, double> remembered_at_;
  // Cooperative mode: each CAV's messages of its last Know (flattened; relay.h), and when that was.
  std::map<std::string, std::vector<Message>> last_received_;
  std::map<std::string, double> last_received_at_;
  // Adds this period's `covers` of `cav`'s oncoming lane to its memory, drops what aged away; returns the memory.
  // A cover is remembered without the bodies of the vehicles known in it (`known`): what stood
  // there is no longer known once its track is gone, so only the empty parts are kept.
  const std::vector<Coverage>& Remember(const VehicleState& cav, const std::vector<Coverage>& covers,
                                        const std::vector<Track>& known, double time);
  TrackStore global_;  // global mode: every vehicle
  TrackStore self_;    // cooperative mode: each CAV's own state and speed memory, sent with its tracks
};

}  // namespace overtake::control
