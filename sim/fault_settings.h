// Faults injected into the closed loop (config section [faults]), to test the controller's
// fallbacks: every rate is 0 by default, and a run without faults draws no random number for
// them (its results are those of a run before faults existed). V2V loss and delay are
// cav.v2v_loss and cav.v2v_delay; SUMO's own teleports are sim.time_to_teleport.
#pragma once

#include <string>

namespace overtake::sim {

struct FaultSettings {
  double solver_failure = 0.0;    // per CAV decision: every solve of the period fails (status error)
  double solver_timeout = 0.0;    // per CAV decision: every solve of the period gets a 0 ms time limit
  double vehicle_removal = 0.0;   // per control period: one vehicle near a random CAV vanishes from SUMO
  double removal_range = 100.0;   // the vanishing vehicle is within this distance of the CAV, m
  double lane_change_drop = 0.0;  // per commanded lane change: the command never reaches SUMO

  // Whether solves are wrapped in the faulty backend (sim/faulty_backend.h).
  bool InjectsSolverFaults() const { return solver_failure > 0 || solver_timeout > 0; }
  bool IsValid(std::string* why) const;
};

}  // namespace overtake::sim
