// The per-point table of a sweep (DIR/summary.csv): the grid values and the key metrics of
// every point that has results.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/sweep/sweep_manifest.h"

namespace overtake::experiments {

struct SweepRow {
  SweepPoint point;
  std::vector<double> metrics;  // MetricColumns() order
};

struct SweepTable {
  std::vector<GridAxis> grid;
  std::vector<SweepRow> rows;        // in grid order
  std::vector<std::string> missing;  // "id: why" of every point without usable results
};

// Rows of the points with results in DIR/runs/<id>/: status ran or skipped, or pending with a
// metrics.json (e.g. run by a Slurm array); failed and stale points are listed as missing.
SweepTable ReadSweepTable(const std::filesystem::path& sweep_dir, const SweepManifest& manifest);

// Significant digits of the numbers in summary.csv and aggregate.csv (tables to read; the
// run folders keep every digit).
inline constexpr int kReportDigits = 6;

// Header: the grid labels (AxisLabels), then MetricColumns() names; NaN as an empty cell.
void WriteSummaryCsv(const std::filesystem::path& path, const SweepTable& table);

}  // namespace overtake::experiments
