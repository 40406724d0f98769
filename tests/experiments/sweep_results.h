// Helpers for the tests that run tiny sweeps with the `overtake` binary: the sweep file, and
// the comparison of two sweep folders' results (executors, --jobs values and interrupted
// sweeps must give the same results).
//
// What "the same" means (README, "Sweeps that lose nothing"): byte-equal metrics.json,
// events.csv, trajectories.csv and config.toml in every point folder, and the same solves.csv
// and summary.csv but for their wall-clock columns (IsClockColumn). Not compared: timing.json
// (all of it is measured on the clock), simulate.log (progress with wall times), run.sumocfg
// and network/ (they hold the run folder's absolute path).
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

// A column measured on the clock, which differs between any two runs of the same point:
// in summary.csv the timing.json columns (solve times wall and CPU, wall time, real-time factor), in
// solves.csv the solve and period times (ms, fallback_ms, period_ms, period_cpu_ms).
inline bool IsClockColumn(const std::string& name) {
  return name.rfind("solve_", 0) == 0 || name.rfind("period_solve_", 0) == 0 ||
         name.rfind("period_cpu_", 0) == 0 || name == "wall_s" ||
         name == "real_time_factor" || name == "ms" || name == "fallback_ms" || name == "period_ms" ||
         name == "period_cpu_ms";
}

// A CSV file's text without its clock columns (the header row names them). Cells are split
// at every comma: the files compared have no quoted commas.
inline std::string CsvWithoutClockColumns(const std::filesystem::path& csv) {
  std::istringstream in(ReadTextFile(csv));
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

// summary.csv without the clock columns; every other cell comes from metrics.json.
inline std::string SummaryWithoutTiming(const std::filesystem::path& sweep_dir) {
  return CsvWithoutClockColumns(sweep_dir / "summary.csv");
}

// Two runs of the same point gave the same results (the files above).
inline void ExpectSameRun(const std::filesystem::path& a, const std::filesystem::path& b) {
  for (const char* file : {"metrics.json", "events.csv", "trajectories.csv", "config.toml"}) {
    const std::string text = ReadTextFile(a / file);
    EXPECT_FALSE(text.empty()) << a / file;
    EXPECT_TRUE(text == ReadTextFile(b / file)) << a / file << " differs from " << b / file;
  }
  EXPECT_TRUE(CsvWithoutClockColumns(a / "solves.csv") == CsvWithoutClockColumns(b / "solves.csv"))
      << a / "solves.csv" << " differs";
}

// The same results in every point folder, and the same summary.csv but for the clock.
inline void ExpectSameResults(const std::filesystem::path& a, const std::filesystem::path& b,
                              const std::vector<std::string>& point_ids) {
  for (const std::string& id : point_ids) ExpectSameRun(a / "runs" / id, b / "runs" / id);
  const std::string summary = SummaryWithoutTiming(a);
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), static_cast<long>(point_ids.size()) + 1) << summary;
  EXPECT_EQ(summary, SummaryWithoutTiming(b));
}

}  // namespace overtake::test_support
