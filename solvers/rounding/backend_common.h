// Small helpers shared by the two rounding backends (internal to overtake_rounding).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "solvers/backend.h"
#include "solvers/rounding/pipeline_settings.h"
#include "solvers/rounding/relaxation.h"
#include "solvers/settings.h"

namespace overtake::rounding::internal {

// The Fields() entries both backends have: the time limit and the pipeline's; each backend
// appends its engine's own fields.
inline std::vector<solvers::SettingField> CommonFields(double* time_limit_ms, PipelineSettings* pipeline) {
  std::vector<solvers::SettingField> fields = {
      {"time_limit_ms", "wall-time limit of one solve, ms (relaxation + polish + repairs)", time_limit_ms},
  };
  for (solvers::SettingField& f : pipeline->Fields()) fields.push_back(std::move(f));
  return fields;
}

// Checks the fields both backends have.
inline bool CommonValid(double time_limit_ms, const PipelineSettings& pipeline, std::string* why) {
  if (!(time_limit_ms > 0.0)) return solvers::RejectSetting(why, "time_limit_ms", "a number > 0", time_limit_ms);
  return pipeline.IsValid(why);
}

// The effective budget of one solve: the backend's limit and the per-solve option, the smaller.
inline TimeBudget MakeBudget(double backend_limit_ms, const solvers::SolveOptions& options,
                             const solvers::Deadline& deadline) {
  double limit = backend_limit_ms;
  if (options.time_limit_ms) limit = std::min(limit, *options.time_limit_ms);
  return TimeBudget{&deadline, limit};
}

}  // namespace overtake::rounding::internal
