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
// key), and looks at DIR/runs/ for earlier results. Writes nothing.
SweepPlan PlanSweep(const std::filesystem::path& sweep_file, const std::filesystem::path& out);

// Creates DIR and the folders of the points still to run (with their point.json) and writes
// DIR/sweep.json.
void PrepareSweepFolder(const SweepPlan& plan, const std::filesystem::path& out);

}  // namespace overtake::experiments
