// Every setting of a simulation run, as plain structs with in-class defaults (the
// paper's values where the paper gives one; docs/simulation.md lists the config keys).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/config.h"
#include "formulation/instance.h"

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

struct CavSettings {
  std::string mode = "cooperative";  // single | cooperative | global
  double sensor_range = 150.0;       // L_s, m (paper: 150)
  double half_width = 0.9;           // L_c, half a vehicle width, m
  int max_observed = 5;              // at most this many vehicles sensed (paper: five)
  bool sense_adjacent_follower = true;  // also sense the nearest vehicle behind in the other lane
  double comm_range = 300.0;         // V2V range, m (the paper gives none)
  double v2v_delay = 0.0;            // message age, s (rounded to controller periods)
  double v2v_loss = 0.0;             // probability that a message is lost, 0..1
  int memory = 4;                    // velocity memory: samples (one per Ts) for the slope
  int accel_horizon = 4;             // H_a: steps the slope is projected, then held
  double length = 5.0;               // CAV length, m
  double track_timeout = 2.0;        // an occluded track is kept (dead reckoning) this long, s
};

struct ControlSettings {
  int horizon = 20;                  // H (paper: 10 s at 0.5 s)
  double period = 0.5;               // Ts, s (paper: 500 ms)
  formulation::Limits limits;        // v̄ 20, A_max 4, A_min -9 (paper)
  formulation::Weights weights;      // γ1 1, γ2 2, γ3 0.5
  formulation::Margins margins;      // 10, 5, 5, 10 (paper)
  double time_limit_ms = 400.0;      // per-solve wall-time limit, ms (inside the 500 ms budget)
  double fallback_margin_scale = 0.5;  // fallback stage 1: re-solve with margins times this (0: skip)
  double fallback_decel = 4.0;       // fallback braking rate, m/s² (> 0)
  double fallback_return_gap = 2.0;  // fallback returns to the own lane with this gap free, m
  bool cautious_leaders = true;      // own-lane leaders are not predicted to accelerate
  bool halted_leader_block = true;   // no oncoming lane behind a halted own-lane leader (SUMO refuses the change)
  bool road_end_wall = true;         // the oncoming lane ends at the road end (a virtual obstacle)
  bool warm_start = true;            // previous plan shifted one step as warm start
};

struct SimulationSettings {
  RoadSettings road;
  RunSettings run;
  TrafficSettings traffic;
  CavSettings cav;
  ControlSettings control;

  bool IsValid(std::string* why) const;
};

// Reads every sim key (marking it known); throws config::ConfigError for a bad value.
SimulationSettings SettingsFromConfig(config::Config& config);

}  // namespace overtake::sim
