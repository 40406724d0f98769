// What a sweep invocation will do, decided before anything is written: every point's
// command and what became of it so far (results there, stale, or still to run).
#pragma once

#include <filesystem>
#include <vector>

#include "experiments/sweep/point_folder.h"
#include "experiments/sweep/sweep_manifest.h"

namespace overtake::experiments {

struct SweepPlan {
  SweepManifest manifest;              // every point; status skipped, stale or pending
  std::vector<PointCommand> commands;  // one per point
  std::vector<std::size_t> todo;       // the points still to run (pending), in point order
};

// Reads the sweep file, expands and validates its grid (SweepError naming the point and the
// key), and looks at DIR/runs/ for earlier results. Writes nothing. DIR must be missing,
// empty or a sweep folder (sweep.json, summary.csv, runs/, parallel/, slurm/, report/):
// anything else there is io::OutputFolderError.
SweepPlan PlanSweep(const std::filesystem::path& sweep_file, const std::filesystem::path& out);

// Removes the temporaries a killed sweep left in DIR, DIR/parallel and DIR/slurm (one sweep
// per folder at a time), creates DIR and the folders of the points still to run (with their
// point.json) and writes DIR/sweep.json. A point folder's own leftovers are cleared by its
// run (sim/run_folder.h).
void PrepareSweepFolder(const SweepPlan& plan, const std::filesystem::path& out);

}  // namespace overtake::experiments
