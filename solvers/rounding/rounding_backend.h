// The one backend class of `ipopt-round` and `nlopt-round`: the relaxation-rounding pipeline
// (relaxation_rounding.h) with the relaxation engine its settings make. A settings struct S
// provides kName, time_limit_ms, pipeline (PipelineSettings), Fields(), IsValid(why) and
// MakeEngine(); CommonFields / CommonValid give the parts every such S shares.
#pragma once

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "solvers/configured_backend.h"
#include "solvers/rounding/pipeline_settings.h"
#include "solvers/rounding/relaxation.h"
#include "solvers/rounding/relaxation_rounding.h"
#include "solvers/settings.h"

namespace overtake::rounding {

// The Fields() entries every rounding backend has: the time limit and the pipeline's; each
// backend appends its engine's own fields.
inline std::vector<solvers::SettingField> CommonFields(double* time_limit_ms, PipelineSettings* pipeline) {
  std::vector<solvers::SettingField> fields = {
      {"time_limit_ms", "wall-time limit of one solve, ms (relaxation + polish + repairs)", time_limit_ms},
  };
  for (solvers::SettingField& f : pipeline->Fields()) fields.push_back(std::move(f));
  return fields;
}

// Checks the fields every rounding backend has.
inline bool CommonValid(double time_limit_ms, const PipelineSettings& pipeline, std::string* why) {
  if (!(time_limit_ms > 0.0)) return solvers::RejectSetting(why, "time_limit_ms", "a number > 0", time_limit_ms);
  return pipeline.IsValid(why);
}

template <class S>
class RoundingBackend final : public solvers::ConfiguredBackend<S> {
 public:
  using solvers::ConfiguredBackend<S>::ConfiguredBackend;

  std::string_view name() const override { return S::kName; }
  bool IsExact(const formulation::Instance&) const override { return false; }

 private:
  solvers::Solution SolveValidated(const formulation::Instance& instance, const solvers::SolveOptions& options,
                                   const solvers::Deadline& deadline) override {
    const S& s = this->settings_;
    // The effective budget: the backend's limit and the per-solve option, the smaller.
    double limit = s.time_limit_ms;
    if (options.time_limit_ms) limit = std::min(limit, *options.time_limit_ms);
    return RunRoundingPipeline(instance, s.MakeEngine(), s.pipeline, TimeBudget{&deadline, limit});
  }
};

}  // namespace overtake::rounding
