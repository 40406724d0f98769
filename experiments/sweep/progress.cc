#include "experiments/sweep/progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace overtake::experiments {

std::string DurationText(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ldh%02ldm%02lds", s / 3600, s / 60 % 60, s % 60);
  } else if (s >= 60) {
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%lds", s);
  }
  return text;
}

std::string ProgressText(const ProgressCounts& c) {
  std::string text = std::to_string(c.done) + "/" + std::to_string(c.total) + " done, " + std::to_string(c.failed) +
                     " failed, " + DurationText(c.elapsed_s) + " elapsed, ETA ";
  if (c.done == 0) return text + "?";
  const double remaining = c.total > c.done ? static_cast<double>(c.total - c.done) : 0.0;
  return text + DurationText(c.elapsed_s * remaining / static_cast<double>(c.done));
}

SweepProgress::SweepProgress(std::size_t total, std::ostream& out, bool terminal) : out_(out), terminal_(terminal) {
  counts_.total = total;
}

void SweepProgress::Finished(const std::string& point_id, const PointResult& result) {
  ++counts_.done;
  const bool failed = !HasResults(result.status);
  counts_.failed += failed;
  counts_.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.1f", result.wall_s);
  const std::string run = point_id + ": " + ToString(result.status) + " in " + wall + " s" +
                          (failed ? " (" + result.message + ")" : "");
  if (terminal_) {
    // "\r\033[K": back to the line start and clear it (ANSI erase to end of line).
    if (failed) out_ << "\r\033[K" << "sweep: " << run << "\n";
    out_ << "\r\033[K" << "sweep: " << ProgressText(counts_) << std::flush;
    drawn_ = true;
  } else {
    out_ << "sweep: " << run << "; " << ProgressText(counts_) << "\n" << std::flush;
  }
}

void SweepProgress::Close() {
  if (drawn_) out_ << "\n" << std::flush;
  drawn_ = false;
}

}  // namespace overtake::experiments
