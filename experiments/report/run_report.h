// `overtake report DIR` for one run folder (has metrics.json): a short text summary and the
// space-time plot DIR/space_time.png drawn by experiments/figures/space_time.sh.
#pragma once

#include <filesystem>
#include <string>

namespace overtake::experiments {

struct RunReportSettings {
  std::filesystem::path space_time_script;  // experiments/figures/space_time.sh
  std::string direction = "ab";             // whose CAVs the space-time plot draws (ab | ba)
};

// The summary text (a few lines: attempts, successes, collisions, speeds, solve times).
std::string RunSummaryText(const std::filesystem::path& run_folder);

// Draws the space-time plot (road length from DIR/config.toml); returns the PNG path, or
// "" with the reason in *why.
std::string DrawSpaceTime(const std::filesystem::path& run_folder, const RunReportSettings& settings, std::string* why);

// The script: $OVERTAKE_SPACE_TIME_SCRIPT, else experiments/figures/space_time.sh under the
// current directory, else under the source tree the binary was built from.
std::filesystem::path FindSpaceTimeScript();

}  // namespace overtake::experiments
