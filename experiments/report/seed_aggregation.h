// Sweep rows grouped over seeds: one group per combination of the other grid values, with
// SeedStatistics per metric (DIR/report/aggregate.csv).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/report/seed_statistics.h"
#include "experiments/report/sweep_table.h"

namespace overtake::experiments {

inline constexpr const char* kSeedKey = "sim.seed";

struct SeedGroup {
  std::vector<Assignment> values;         // the grid values except the seed axis
  std::vector<SeedStatistics> metrics;    // MetricColumns() order
  int runs = 0;                           // rows (seeds) in the group
};

struct SeedAggregate {
  std::vector<GridAxis> axes;   // the grid without the seed axis
  std::vector<std::string> labels;  // their labels as in summary.csv
  std::vector<SeedGroup> groups;    // in grid order of first appearance
};

// Groups by every grid axis except `seed_key` (each row its own group when the grid has
// no seed axis). Every metric gets Summarize over its seeds (a t-interval clipped at 0), but
// success_ratio, which is the pooled successes / attempts with its Wilson interval.
SeedAggregate AggregateOverSeeds(const SweepTable& table, const std::string& seed_key = kSeedKey);

// Header: labels, runs, then per metric <name>_mean, _lo, _hi, _min, _max (success_ratio:
// pooled mean and Wilson interval; min and max over the seeds' ratios).
void WriteAggregateCsv(const std::filesystem::path& path, const SeedAggregate& aggregate);

}  // namespace overtake::experiments
