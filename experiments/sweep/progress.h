// Progress of a sweep's runs on stderr: runs done of the total, failed, elapsed, ETA.
// On a terminal one status line is redrawn in place (carriage return); otherwise (a log
// file, a pipe, a Slurm or CI log) each finished run gives one plain line, so that logs do
// not fill with control characters.
#pragma once

#include <chrono>
#include <cstddef>
#include <ostream>
#include <string>

#include "experiments/sweep/point_status.h"

namespace overtake::experiments {

struct ProgressCounts {
  std::size_t total = 0;   // runs this invocation starts
  std::size_t done = 0;    // finished, failed ones included
  std::size_t failed = 0;  // finished without results
  double elapsed_s = 0.0;  // since the first run started
};

// "3/18 done, 1 failed, 1m05s elapsed, ETA 4m10s". The ETA assumes the remaining runs take
// as long on average as the finished ones at the same concurrency:
// ETA = elapsed · (total − done) / done; "ETA ?" before the first run has finished.
std::string ProgressText(const ProgressCounts& counts);

// 65 -> "1m05s", 3725 -> "1h02m05s", 9.4 -> "9s".
std::string DurationText(double seconds);

class SweepProgress {
 public:
  // `terminal`: redraw one line in place (pass isatty(STDERR_FILENO) for std::cerr).
  SweepProgress(std::size_t total, std::ostream& out, bool terminal);

  // After each run: counts it, prints failures on their own line (with the reason) and
  // the status line.
  void Finished(const std::string& point_id, const PointResult& result);
  // Ends the redrawn line (a newline on a terminal); nothing otherwise.
  void Close();

 private:
  std::ostream& out_;
  bool terminal_;
  ProgressCounts counts_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  bool drawn_ = false;  // a status line is on the terminal, without its newline
};

}  // namespace overtake::experiments
