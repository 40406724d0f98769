// The paper's figures from a seed aggregate, drawn by gnuplot into DIR/report/:
//   success_ratio_over_flow.png, attempts_per_cav_over_flow.png   (when traffic.flow varies)
//   success_ratio_over_penetration.png, attempts_per_cav_over_penetration.png
//                                                                (when traffic.penetration varies)
//   solve_time.png: solve-time p50 and p99 per point, log scale, with the 500 ms budget.
// One line per combination of the other grid values (the mode, in the paper's figures):
// the mean over seeds, with bars for the 95% interval when there are several seeds.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/report/seed_aggregation.h"

namespace overtake::experiments {

struct FigureSettings {
  std::string context;              // second title line, e.g. "penetration 0.25, 600 s per run"
  double control_period_ms = 500.0; // the solve-time budget line (Ts)
};

struct Figure {
  std::string file;     // PNG file name in the report folder
  std::string caption;  // one line for report.md
};

// The legend title of the series of grid values `values` over axis `x` (`labels`: the axes'
// labels): the paper's mode names, "+ plans" for v2v.share_plans = true ("cooperative (V2V)
// + plans"); other keys as label=value, unless the series has a single key.
std::string SeriesTitle(const std::vector<Assignment>& values, std::size_t x, const std::vector<std::string>& labels);

// Draws every figure the grid allows; a figure gnuplot could not draw is left out and its
// reason appended to *problems.
std::vector<Figure> DrawSweepFigures(const std::filesystem::path& report_dir, const SeedAggregate& aggregate,
                                     const FigureSettings& settings, std::vector<std::string>* problems);

}  // namespace overtake::experiments
