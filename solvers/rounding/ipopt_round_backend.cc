#include "solvers/rounding/ipopt_round_backend.h"

#include "solvers/rounding/backend_common.h"
#include "solvers/rounding/ipopt_relaxation.h"

namespace overtake::rounding {

std::vector<solvers::SettingField> IpoptRoundSettings::Fields() {
  return {
      {"time_limit_ms", "wall-time limit of one solve, ms (relaxation + polish + repairs)", &time_limit_ms},
      {"threshold", "D(j) = 1 iff the relaxed D(j) >= threshold, in (0, 1]", &threshold},
      {"repair", "run repairs R1 (threshold sweep), R2 (keep lane), R3 (own lane from step t) when the rounding fails",
       &repair},
      {"threshold_sweep", "0 off, 1 sweep every relaxed D value as threshold only as repair R1, 2 always (best kept)",
       &threshold_sweep},
      {"consistent_sides", "one disjunction side per run of steps in a vehicle's lane instead of per step",
       &consistent_sides},
      {"tolerance", "Ipopt tol: desired scaled KKT error of the relaxation", &tolerance},
      {"max_iterations", "Ipopt max_iter: interior-point iterations of the relaxation", &max_iterations},
      {"print_level", "Ipopt print_level: 0 silent .. 12 verbose (stdout)", &print_level},
  };
}

bool IpoptRoundSettings::IsValid(std::string* why) const {
  if (!internal::CommonValid(time_limit_ms, threshold, threshold_sweep, why)) return false;
  if (!(tolerance > 0.0)) return internal::Fail(why, "tolerance", "a number > 0", tolerance);
  if (max_iterations < 0) return internal::Fail(why, "max_iterations", "an integer >= 0", max_iterations);
  if (print_level < 0 || print_level > 12) return internal::Fail(why, "print_level", "an integer in 0..12", print_level);
  return true;
}

IpoptRoundBackend::IpoptRoundBackend(const Settings& settings) : settings_(settings) {}

solvers::Solution IpoptRoundBackend::SolveValidated(const formulation::Instance& instance,
                                                    const solvers::SolveOptions& options,
                                                    const solvers::Deadline& deadline) {
  nlp::IpoptQpSettings ipopt;
  ipopt.tolerance = settings_.tolerance;
  ipopt.max_iterations = settings_.max_iterations;
  ipopt.print_level = settings_.print_level;
  PipelineSettings pipeline;
  pipeline.threshold = settings_.threshold;
  pipeline.repair = settings_.repair;
  pipeline.consistent_sides = settings_.consistent_sides;
  pipeline.threshold_sweep = settings_.threshold_sweep;
  return RunRoundingPipeline(instance, MakeIpoptEngine(ipopt), pipeline,
                             internal::MakeBudget(settings_.time_limit_ms, options, deadline));
}

}  // namespace overtake::rounding
