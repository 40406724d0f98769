// What one CAV keeps about the vehicles it has seen: the last state and a velocity
// memory (one speed sample per controller period) per tracked vehicle.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "control/scene.h"

namespace overtake::control {

struct Track {
  VehicleState state;          // last observed state (global axis)
  double time = 0.0;           // when it was observed, s
  std::vector<double> speeds;  // velocity memory, oldest first, one sample per observation
};

class TrackStore {
 public:
  // Records an observation at `time`; the memory keeps the last `memory` speeds.
  void Observe(double time, const VehicleState& v, int memory);
  // Drops tracks not observed since `now - timeout` (their memory is stale).
  void Expire(double now, double timeout);
  // Tracks observed exactly at `time` (the observed set of that instant).
  std::vector<Track> ObservedAt(double time) const;
  const std::map<std::string, Track>& tracks() const { return tracks_; }

 private:
  std::map<std::string, Track> tracks_;
};

}  // namespace overtake::control
