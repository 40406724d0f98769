// Small helpers shared by the two rounding backends (internal to overtake_rounding).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include <vector>

#include "solvers/backend.h"
#include "solvers/rounding/relaxation.h"
#include "solvers/rounding/relaxation_rounding.h"
#include "solvers/settings.h"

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

// The Fields() entries of the settings both backends have (time limit and pipeline), for a
// settings struct S with those members; each backend appends its engine's own fields.
template <class S>
std::vector<solvers::SettingField> CommonFields(S& s) {
  return {
      {"time_limit_ms", "wall-time limit of one solve, ms (relaxation + polish + repairs)", &s.time_limit_ms},
      {"threshold", "D(j) = 1 iff the relaxed D(j) >= threshold, in (0, 1]", &s.threshold},
      {"repair", "run repairs R1 (threshold sweep), R2 (keep lane), R3 (own lane from step t) when the rounding fails",
       &s.repair},
      {"threshold_sweep", "0 off, 1 sweep every relaxed D value as threshold only as repair R1, 2 always (best kept)",
       &s.threshold_sweep},
      {"consistent_sides", "one disjunction side per run of steps in a vehicle's lane instead of per step",
       &s.consistent_sides},
  };
}

// The pipeline part of a backend's settings.
template <class S>
PipelineSettings ToPipeline(const S& s) {
  PipelineSettings pipeline;
  pipeline.threshold = s.threshold;
  pipeline.repair = s.repair;
  pipeline.consistent_sides = s.consistent_sides;
  pipeline.threshold_sweep = s.threshold_sweep;
  return pipeline;
}

// The effective budget of one solve: the backend's limit and the per-solve option, the smaller.
inline TimeBudget MakeBudget(double backend_limit_ms, const solvers::SolveOptions& options,
                             const solvers::Deadline& deadline) {
  double limit = backend_limit_ms;
  if (options.time_limit_ms) limit = std::min(limit, *options.time_limit_ms);
  return TimeBudget{&deadline, limit};
}

}  // namespace overtake::rounding::internal
