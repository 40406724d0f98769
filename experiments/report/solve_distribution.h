// The closed-loop solve-time distribution of a sweep, per series: the empirical CDF of the
// per-decision solve time (solves.csv `period_ms`: every solve of one decision, what the
// control budget sees; `ms` in runs written before that column), pooled over the runs of each
// series (the grid values but the seed and the flow / penetration axis: the mode, or the
// backend), drawn on a log time axis with the control period and the paper's 32.36 ms mean
// marked (solve_time_distribution.png and .svg), with its quantiles in report.md.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/report/sweep_figures.h"
#include "experiments/report/sweep_table.h"

namespace overtake::experiments {

struct SolveQuantiles {
  std::string series;
  std::size_t decisions = 0;
  double p50 = 0, p90 = 0, p99 = 0, p999 = 0, max = 0;
  double over_budget = 0;  // share of decisions whose solves took longer than the control period
};

// Quantile q in [0, 1] of sorted `x` (nearest rank: the value at rank ceil(q n)); NaN when empty.
double NearestRank(const std::vector<double>& sorted, double q);

// Reads the runs' solves.csv, draws the figure into `report_dir` (appending it to *figures,
// or the reason to *problems) and returns the quantiles per series (series without a solve,
// the baselines, are left out).
std::vector<SolveQuantiles> DrawSolveDistribution(const std::filesystem::path& sweep_dir,
                                                  const std::filesystem::path& report_dir, const SweepTable& table,
                                                  const FigureSettings& settings, std::vector<Figure>* figures,
                                                  std::vector<std::string>* problems);

// The report.md section of the quantiles ("" when there are none).
std::string SolveDistributionMarkdown(const std::vector<SolveQuantiles>& quantiles, double control_period_ms);

}  // namespace overtake::experiments
