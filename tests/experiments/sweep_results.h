// Helpers for the tests that run tiny sweeps with the `overtake` binary: the sweep file, and
// the comparison of two sweep folders' results (executors must give the same results).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/temp_files.h"

namespace overtake::test_support {

// DIR/<name>.toml: demo.toml with `grid` (TOML lines of the [grid] table), no warm-up and
// `duration_s` of simulated time per run.
inline std::filesystem::path WriteTinySweep(const std::filesystem::path& dir, const std::string& name,
                                            const std::string& grid, int duration_s) {
  const std::filesystem::path file = dir / (name + ".toml");
  std::ofstream(file) << "base = \"" << OVERTAKE_SOURCE_DIR << "/experiments/configs/demo.toml\"\n[grid]\n"
                      << grid << "[set]\n\"sim.duration\" = " << duration_s << "\n\"sim.warmup\" = 0\n";
  return file;
}

// A summary.csv column measured on the clock (timing.json: solve times, wall time,
// real-time factor), which differs between any two runs of the same point.
inline bool IsClockColumn(const std::string& name) {
  return name.rfind("solve_", 0) == 0 || name.rfind("period_solve_", 0) == 0 || name == "wall_s" ||
         name == "real_time_factor";
}

// summary.csv without the clock columns; every other cell comes from metrics.json.
inline std::string SummaryWithoutTiming(const std::filesystem::path& sweep_dir) {
  std::istringstream in(ReadTextFile(sweep_dir / "summary.csv"));
  std::string line, out;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::string cell, row;
    for (std::size_t k = 0; std::getline(cells, cell, ','); ++k) {
      if (keep.size() <= k) keep.push_back(!IsClockColumn(cell));  // the header row decides
      if (keep[k]) row += cell + ",";
    }
    out += row + "\n";
  }
  return out;
}

// The same metrics.json in every point folder, and the same summary.csv but for the clock.
inline void ExpectSameResults(const std::filesystem::path& a, const std::filesystem::path& b,
                              const std::vector<std::string>& point_ids) {
  for (const std::string& id : point_ids) {
    const std::string metrics = ReadTextFile(a / "runs" / id / "metrics.json");
    EXPECT_FALSE(metrics.empty()) << a / "runs" / id / "metrics.json";
    EXPECT_EQ(metrics, ReadTextFile(b / "runs" / id / "metrics.json")) << id;
  }
  const std::string summary = SummaryWithoutTiming(a);
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), static_cast<long>(point_ids.size()) + 1) << summary;
  EXPECT_EQ(summary, SummaryWithoutTiming(b));
}

}  // namespace overtake::test_support
