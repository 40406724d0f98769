// DIR/sweep.json ("overtake-sweep/1"): the sweep file, base config, grid, fixed overrides,
// and every point with its values and status. Rewritten (atomically) after each point, so
// it can be watched while a sweep runs; `overtake report` reads it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/sweep/grid.h"
#include "experiments/sweep/point_status.h"
#include "experiments/sweep/sweep_spec.h"

namespace overtake::experiments {

struct SweepManifest {
  SweepSpec spec;
  std::vector<SweepPoint> points;
  std::vector<PointResult> results;  // one per point
};

void WriteSweepManifest(const std::filesystem::path& path, const SweepManifest& manifest);
// Throws SweepError naming the file and the field when it is not an overtake-sweep/1 file.
SweepManifest ReadSweepManifest(const std::filesystem::path& path);

}  // namespace overtake::experiments
