// What became of one sweep point.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace overtake::experiments {

enum class PointStatus {
  kPending,  // not run (yet)
  kRan,      // run by this invocation, metrics.json written
  kSkipped,  // metrics.json was already there from the same overrides (resumed sweep)
  kFailed,   // the run exited non-zero or wrote no metrics.json; earlier results untouched
  kStale,    // metrics.json is there but from different overrides: not rerun, not used
};

const char* ToString(PointStatus status);
PointStatus PointStatusFromString(const std::string& text);  // kPending for an unknown text
// Results usable in a summary: kRan or kSkipped.
inline bool HasResults(PointStatus s) { return s == PointStatus::kRan || s == PointStatus::kSkipped; }

struct PointResult {
  PointStatus status = PointStatus::kPending;
  int exit_code = 0;      // of `overtake simulate`; -signal when killed by a signal
  double wall_s = 0.0;    // wall time of the run, s (0 when not run now)
  std::string message = "not run";  // why it failed, or where its log is
};

// Called by an executor after each point finishes, with its index into the sweep's commands.
using PointFinished = std::function<void(std::size_t index, const PointResult& result)>;

}  // namespace overtake::experiments
