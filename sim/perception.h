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

#include "sim/scene.h"
#include "sim/sensing.h"
#include "sim/settings.h"
#include "sim/tracks.h"
#include "sim/v2v.h"

namespace overtake::sim {

enum class Mode { kSingle, kCooperative, kGlobal };
Mode ModeFromString(const std::string& mode);  // "single" | "cooperative" | "global"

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
  Perception(const SimulationSettings& settings, std::uint64_t seed);
  // Senses at `time`: each CAV updates its tracks from its observed set (global mode: one
  // store of every vehicle); in cooperative mode each CAV then broadcasts its state and tracks.
  void Sense(double time, const Scene& scene);
  // The known vehicles of `cav` at `time` (the time of the last Sense), aged to `time`.
  std::vector<Track> Known(const VehicleState& cav, double time);
  void Forget(const std::string& cav) { stores_.erase(cav); }
  const TrackStore* Store(const std::string& cav) const {
    auto it = stores_.find(cav);
    return it == stores_.end() ? nullptr : &it->second;
  }

 private:
  SimulationSettings settings_;
  Mode mode_;
  SensorSettings sensor_;
  Channel channel_;
  std::map<std::string, TrackStore> stores_;
  TrackStore global_;  // global mode: every vehicle
  TrackStore self_;    // cooperative mode: each CAV's own state and speed memory, sent with its tracks
};

}  // namespace overtake::sim
