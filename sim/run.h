// One closed-loop SUMO run: `overtake simulate --config FILE --out DIR`.
#pragma once

#include <filesystem>
#include <string>

#include "config/config.h"
#include "sim/sumo_world.h"

namespace overtake::sim {

struct RunOptions {
  std::filesystem::path out;            // run folder (created; an earlier run's files in it are replaced)
  std::filesystem::path dump_instances; // folder for overtake-miqp/1 instances ("" = none), cleared like `out`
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
// outputs of sim.sumo_outputs), metrics.json last: a folder with metrics.json is complete.
// DIR (and the dump folder) must be missing, empty or an earlier run's (sim/run_folder.h):
// otherwise io::OutputFolderError before anything is written; an earlier run's files, and a
// killed run's temporaries, are removed first, so that no file of it is mixed with this run's.
// Throws on failure.
RunSummary RunSimulation(config::Config& config, const RunOptions& options);

}  // namespace overtake::sim
