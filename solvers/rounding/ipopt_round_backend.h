// Backend `ipopt-round`: the continuous relaxation of the big-M MIQP solved with Ipopt
// (TNLP, exact derivatives, quiet), rounded, polished by the active-set QP and repaired
// (relaxation_rounding.h). A heuristic: `feasible` with the relaxation bound, or `no_solution`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "solvers/configured_backend.h"
#include "solvers/rounding/pipeline_settings.h"
#include "solvers/settings.h"

namespace overtake::rounding {

struct IpoptRoundSettings {
  double time_limit_ms = 500.0;  // wall-time limit of one solve, ms (relaxation + polish + repairs)
  PipelineSettings pipeline;     // rounding, threshold sweep, polish and repairs (keys threshold, ...)
  double tolerance = 1e-8;       // Ipopt `tol`: desired scaled KKT error of the relaxation
  int max_iterations = 3000;     // Ipopt `max_iter`: interior-point iterations of the relaxation
  int print_level = 0;           // Ipopt `print_level`: 0 silent .. 12 verbose (process stdout)

  std::vector<solvers::SettingField> Fields();
  bool IsValid(std::string* why) const;
  double TimeLimitMs() const { return time_limit_ms; }
};

class IpoptRoundBackend final : public solvers::ConfiguredBackend<IpoptRoundSettings> {
 public:
  using ConfiguredBackend::ConfiguredBackend;

  std::string_view name() const override { return "ipopt-round"; }
  bool IsExact(const formulation::Instance&) const override { return false; }

 private:
  solvers::Solution SolveValidated(const formulation::Instance& instance, const solvers::SolveOptions& options,
                                   const solvers::Deadline& deadline) override;
};

}  // namespace overtake::rounding
