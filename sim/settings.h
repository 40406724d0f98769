// Every setting of a simulation run, as plain structs with in-class defaults (the
// paper's values where the paper gives one; docs/simulation.md lists the config keys).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/config.h"
#include "control/settings.h"
#include "sim/fault_settings.h"
#include "sim/sumo_outputs.h"

namespace overtake::sim {

struct RoadSettings {
  double length = 2000.0;      // road length, m (paper: 2 km)
  double speed_limit = 20.0;   // v̄, m/s (paper: 20)
  double lane_width = 3.2;     // L_w, m
};

struct RunSettings {
  double duration = 3600.0;          // simulated time, s (paper: 1 h)
  double warmup = 300.0;             // first seconds excluded from metrics, s
  double step = 0.1;                 // SUMO step, s (paper: 100 ms)
  std::uint64_t seed = 1;            // fixes SUMO's and the demand's randomness
  double trajectory_interval = 1.0;  // s between trajectories.csv rows (0: none)
  double time_to_teleport = 120.0;   // SUMO --time-to-teleport, s (deadlocks), <= 0: off
  std::string collision_action = "remove";  // SUMO --collision.action
  double progress_interval = 5.0;    // wall seconds between progress lines on stderr (0: off)
  bool sumo_ssm = false;             // SUMO's SSM device, HDV emergency warnings (sim/sumo_ssm.h)
  // Every N-th measured decision behind a slower leader (safe profile) also measures the sight
  // its pass needs (control/needed_sight.h); 0: never. Extra solves, outside the period's timing.
  int sight_needed_every = 0;
  std::vector<SumoOutput> sumo_outputs;  // SUMO's own output files in the run folder (sim/sumo_outputs.h)
};

struct TrafficSettings {
  double flow = 6.0;                 // insertions, veh/min per direction
  double penetration = 0.25;         // share of CAVs among inserted vehicles, 0..1
  double hdv_speed = 10.0;           // configured mean HDV speed, m/s (paper: 10)
  double hdv_speed_dev = 0.05;       // relative spread of the HDV desired speed (speedDev)
  double hdv_sigma = 0.5;            // Krauss driver imperfection sigma, 0..1
  double hdv_sigma_step = 1.0;       // Krauss sigmaStep: seconds between dawdling draws
  double hdv_calibration = 1.08;     // desired-speed factor: desired = hdv_speed * factor (measured, docs)
  bool hdv_opposite_overtaking = false;  // HDVs may overtake through the oncoming lane (LC2013)
  // Vehicles placed at t = 0: "type:dir:pos:speed", type cav|hdv, dir ab|ba,
  // pos along its own direction (m), speed m/s (an HDV keeps it as its maximum speed).
  std::vector<std::string> scenario;
};

struct SimulationSettings {
  RoadSettings road;
  RunSettings run;
  TrafficSettings traffic;
  control::CavSettings cav;
  control::ControlSettings control;
  FaultSettings faults;

  bool IsValid(std::string* why) const;
};

// Reads every sim key (marking it known); throws config::ConfigError for a bad value.
SimulationSettings SettingsFromConfig(config::Config& config);

}  // namespace overtake::sim
