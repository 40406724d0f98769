// Backend `nlopt-round`: the same pipeline as `ipopt-round` (relaxation_rounding.h) with the
// relaxation solved by NLopt's SLSQP (nlopt_relaxation.h), to compare two NLP engines.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "solvers/rounding/nlopt_relaxation.h"
#include "solvers/rounding/pipeline_settings.h"
#include "solvers/rounding/relaxation.h"
#include "solvers/rounding/rounding_backend.h"
#include "solvers/settings.h"

namespace overtake::rounding {

struct NloptRoundSettings {
  static constexpr std::string_view kName = "nlopt-round";
  double time_limit_ms = 500.0;  // wall-time limit of one solve, ms (relaxation + polish + repairs)
  PipelineSettings pipeline;     // rounding, threshold sweep, polish and repairs (keys threshold, ...)
  // SLSQP's options of the relaxation; the keys are ftol_rel, xtol_rel, constraint_tolerance,
  // max_evaluations and print_level. NLopt's maxtime is the time left of each solve.
  NloptRelaxationSettings relaxation;

  std::vector<solvers::SettingField> Fields();
  bool IsValid(std::string* why) const;
  double TimeLimitMs() const { return time_limit_ms; }
  RelaxationEngine MakeEngine() const { return MakeNloptEngine(relaxation); }
};

using NloptRoundBackend = RoundingBackend<NloptRoundSettings>;

}  // namespace overtake::rounding
