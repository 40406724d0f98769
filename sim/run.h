// One closed-loop SUMO run: `overtake simulate --config FILE --out DIR`.
#pragma once

#include <filesystem>
#include <string>

#include "config/config.h"
#include "sim/sumo_world.h"

namespace overtake::sim {

struct RunOptions {
  std::filesystem::path out;            // run folder (created)
  std::filesystem::path dump_instances; // folder for overtake-miqp/1 instances ("" = none)
  int dump_every = 1;                   // dump every N-th solve
  bool progress = true;                 // progress line on stderr
  GuiOptions gui;                       // --gui: the same loop driving sumo-gui (sim/sumo_world.h)
};

struct RunSummary {
  double wall_s = 0.0;
  double simulated_s = 0.0;
  std::string metrics_json;  // the metrics.json text
};

// Reads the settings from `config` (unknown keys are an error), builds the road into
// DIR/network, runs SUMO and the CAV controllers, and writes DIR/config.toml, run.sumocfg,
// metrics.json, timing.json, events.csv, solves.csv, trajectories.csv (and SUMO's own
// outputs of sim.sumo_outputs). Throws on failure; files already in DIR are only replaced by
// complete new ones.
RunSummary RunSimulation(config::Config& config, const RunOptions& options);

}  // namespace overtake::sim
