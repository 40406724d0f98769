// Draws the faults of [faults] (sim/fault_settings.h) from a stream of its own, in the loop's
// deterministic decision order, and counts every fault it injects.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "control/scene.h"
#include "sim/fault_settings.h"

namespace overtake::sim {

// What the solves of one CAV decision suffer.
enum class SolverFault { kNone, kFailure, kTimeout };

struct FaultCounts {
  long solver_failures = 0;      // decisions whose every solve failed
  long solver_timeouts = 0;      // decisions whose every solve had a 0 ms time limit
  long vehicles_removed = 0;     // vehicles that vanished between periods
  long lane_changes_dropped = 0; // commanded lane changes that never reached SUMO
};

// The counts as metrics.json's "faults" object.
nlohmann::json FaultCountsJson(const FaultCounts& counts);

class FaultInjector {
 public:
  FaultInjector(FaultSettings settings, std::uint64_t seed) : settings_(settings), rng_(seed) {}

  // The fault of one CAV decision: a failure with probability solver_failure, else a timeout
  // with probability solver_timeout.
  SolverFault DrawSolverFault();
  // Whether one commanded lane change is dropped.
  bool DropLaneChange();
  // With probability vehicle_removal, a vehicle to remove: a uniformly drawn CAV, then a
  // uniformly drawn other vehicle within removal_range of it; none if it has no neighbour.
  std::optional<std::string> DrawRemoval(const control::Scene& scene);

  const FaultCounts& counts() const { return counts_; }

 private:
  bool Draw(double probability);

  FaultSettings settings_;
  std::mt19937_64 rng_;
  FaultCounts counts_;
};

}  // namespace overtake::sim
