// Backend `ipopt-round`: the continuous relaxation of the big-M MIQP solved with Ipopt
// (TNLP, exact derivatives, quiet), rounded, polished by the active-set QP and repaired
// (relaxation_rounding.h). A heuristic: `feasible` with the relaxation bound, or `no_solution`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "solvers/nlp/ipopt_qp.h"
#include "solvers/rounding/pipeline_settings.h"
#include "solvers/rounding/relaxation.h"
#include "solvers/rounding/rounding_backend.h"
#include "solvers/settings.h"

namespace overtake::rounding {

struct IpoptRoundSettings {
  static constexpr std::string_view kName = "ipopt-round";
  double time_limit_ms = 500.0;  // wall-time limit of one solve, ms (relaxation + polish + repairs)
  PipelineSettings pipeline;     // rounding, threshold sweep, polish and repairs (keys threshold, ...)
  // Ipopt's options of the relaxation; the keys are tolerance (`tol`), max_iterations
  // (`max_iter`) and print_level (0 silent .. 12 verbose, process stdout). Its wall and CPU
  // limits are the time left of each solve. Mehrotra's predictor-corrector: 5-35 % less CPU
  // time per solve than Ipopt's default barrier update, the same plans (docs/decisions/rounding.md).
  nlp::IpoptQpSettings ipopt{.mehrotra_algorithm = true};

  std::vector<solvers::SettingField> Fields();
  bool IsValid(std::string* why) const;
  double TimeLimitMs() const { return time_limit_ms; }
  RelaxationEngine MakeEngine() const;
};

using IpoptRoundBackend = RoundingBackend<IpoptRoundSettings>;

}  // namespace overtake::rounding
