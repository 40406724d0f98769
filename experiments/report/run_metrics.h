// The key metrics of one `overtake simulate` run folder, read from metrics.json (format
// overtake-metrics/1) and timing.json: one number per column of summary.csv (NaN when null
// or absent, e.g. the success ratio of a run without attempts).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/metrics.h"

namespace overtake::experiments {

// The "format" of metrics.json, written by sim/run.cc.
using sim::kMetricsFormat;

struct MetricColumn {
  const char* name;     // column in summary.csv / aggregate.csv
  const char* file;     // "metrics" or "timing"
  const char* pointer;  // JSON pointer; in timing.json "/solve" is the run's one backend entry of solve_ms
  const char* label;    // for tables and axes, with the unit
};

// Every column, in summary.csv order.
const std::vector<MetricColumn>& MetricColumns();
// Index of a column by name; throws std::out_of_range for an unknown name.
std::size_t MetricIndex(const std::string& name);

// Values in MetricColumns() order. Throws std::runtime_error naming the file when
// metrics.json is missing, unreadable or not overtake-metrics/1; a missing timing.json
// leaves the timing columns NaN.
std::vector<double> ReadRunMetrics(const std::filesystem::path& run_folder);

}  // namespace overtake::experiments
