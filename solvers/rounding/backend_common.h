// Small helpers shared by the two rounding backends (internal to overtake_rounding).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "solvers/backend.h"
#include "solvers/rounding/relaxation.h"

namespace overtake::rounding::internal {

inline bool Fail(std::string* why, const std::string& field, const std::string& expected, double got) {
  std::string shown = std::to_string(got);
  if (got == std::floor(got) && std::abs(got) < 1e15) shown = std::to_string(static_cast<long long>(got));
  *why = field + ": expected " + expected + ", got " + shown;
  return false;
}

// Checks the fields both backends have.
inline bool CommonValid(double time_limit_ms, double threshold, int threshold_sweep, std::string* why) {
  if (!(time_limit_ms > 0.0)) return Fail(why, "time_limit_ms", "a number > 0", time_limit_ms);
  if (!(threshold > 0.0 && threshold <= 1.0)) return Fail(why, "threshold", "a number in (0, 1]", threshold);
  if (threshold_sweep < 0 || threshold_sweep > 2) return Fail(why, "threshold_sweep", "0, 1 or 2", threshold_sweep);
  return true;
}

// The effective budget of one solve: the backend's limit and the per-solve option, the smaller.
inline TimeBudget MakeBudget(double backend_limit_ms, const solvers::SolveOptions& options,
                             const solvers::Deadline& deadline) {
  double limit = backend_limit_ms;
  if (options.time_limit_ms) limit = std::min(limit, *options.time_limit_ms);
  return TimeBudget{&deadline, limit};
}

}  // namespace overtake::rounding::internal
