// Backend `nlopt-round`: the same pipeline as `ipopt-round` (relaxation_rounding.h) with the
// relaxation solved by NLopt's SLSQP (nlopt_relaxation.h), to compare two NLP engines.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "solvers/configured_backend.h"
#include "solvers/rounding/nlopt_relaxation.h"
#include "solvers/rounding/pipeline_settings.h"
#include "solvers/settings.h"

namespace overtake::rounding {

struct NloptRoundSettings {
  double time_limit_ms = 500.0;        // wall-time limit of one solve, ms (relaxation + polish + repairs)
  PipelineSettings pipeline;           // rounding, threshold sweep, polish and repairs (keys threshold, ...)
  double ftol_rel = 1e-10;             // SLSQP stops when |Δf| <= ftol_rel |f| (NLopt ftol_rel)
  double xtol_rel = 1e-8;              // SLSQP stops when |Δx_i| <= xtol_rel |x_i| (NLopt xtol_rel)
  double constraint_tolerance = 1e-8;  // tolerance of each inequality row, in row units (m, m/s)
  int max_evaluations = 1000;          // cap on objective evaluations of SLSQP (NLopt maxeval), >= 1
  int print_level = 0;                 // 0 silent, 1 one line per relaxation on stderr, 2 also every evaluation

  std::vector<solvers::SettingField> Fields();
  bool IsValid(std::string* why) const;
  double TimeLimitMs() const { return time_limit_ms; }
};

class NloptRoundBackend final : public solvers::ConfiguredBackend<NloptRoundSettings> {
 public:
  using ConfiguredBackend::ConfiguredBackend;

  std::string_view name() const override { return "nlopt-round"; }
  bool IsExact(const formulation::Instance&) const override { return false; }

 private:
  solvers::Solution SolveValidated(const formulation::Instance& instance, const solvers::SolveOptions& options,
                                   const solvers::Deadline& deadline) override;
};

}  // namespace overtake::rounding
