// Backend `ipopt-round`: the continuous relaxation of the big-M MIQP solved with Ipopt
// (TNLP, exact derivatives, quiet), rounded, polished by the active-set QP and repaired
// (relaxation_rounding.h). A heuristic: `feasible` with the relaxation bound, or `no_solution`.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "solvers/configured_backend.h"
#include "solvers/rounding/relaxation_rounding.h"
#include "solvers/settings.h"

namespace overtake::rounding {

struct IpoptRoundSettings {
  double time_limit_ms = 500.0;    // wall-time limit of one solve, ms (relaxation + polish + repairs)
  double threshold = 0.5;          // D(j) = 1 iff the relaxed D(j) >= threshold, in (0, 1]
  bool repair = true;              // run repairs R1 (threshold sweep), R2 (keep lane), R3 (own lane from step t) when the rounding fails
  int threshold_sweep = 2;           // 0 off, 1 sweep thresholds only as repair R1, 2 always (best of rounding and sweep)
  bool consistent_sides = true;  // one disjunction side per run of steps in a vehicle's lane (else per step)
  double tolerance = 1e-8;         // Ipopt `tol`: desired scaled KKT error of the relaxation
  int max_iterations = 3000;       // Ipopt `max_iter`: interior-point iterations of the relaxation
  int print_level = 0;             // Ipopt `print_level`: 0 silent .. 12 verbose (process stdout)

  std::vector<solvers::SettingField> Fields();
  bool IsValid(std::string* why) const;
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
