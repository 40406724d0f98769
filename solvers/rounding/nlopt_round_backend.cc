#include "solvers/rounding/nlopt_round_backend.h"

#include "solvers/rounding/backend_common.h"

namespace overtake::rounding {
namespace {

NloptRelaxationSettings ToRelaxation(const NloptRoundSettings& s) {
  NloptRelaxationSettings r;
  r.ftol_rel = s.ftol_rel;
  r.xtol_rel = s.xtol_rel;
  r.constraint_tolerance = s.constraint_tolerance;
  r.max_evaluations = s.max_evaluations;
  r.print_level = s.print_level;
  return r;
}

}  // namespace

std::vector<solvers::SettingField> NloptRoundSettings::Fields() {
  return {
      {"time_limit_ms", "wall-time limit of one solve, ms (relaxation + polish + repairs)", &time_limit_ms},
      {"threshold", "D(j) = 1 iff the relaxed D(j) >= threshold, in (0, 1]", &threshold},
      {"repair", "run repairs R1 (threshold sweep), R2 (keep lane), R3 (own lane from step t) when the rounding fails",
       &repair},
      {"threshold_sweep", "0 off, 1 sweep every relaxed D value as threshold only as repair R1, 2 always (best kept)",
       &threshold_sweep},
      {"consistent_sides", "one disjunction side per run of steps in a vehicle's lane instead of per step",
       &consistent_sides},
      {"ftol_rel", "SLSQP stops when |df| <= ftol_rel |f| (NLopt ftol_rel)", &ftol_rel},
      {"xtol_rel", "SLSQP stops when |dx_i| <= xtol_rel |x_i| (NLopt xtol_rel)", &xtol_rel},
      {"constraint_tolerance", "tolerance of each inequality row of the relaxation, row units (m, m/s)",
       &constraint_tolerance},
      {"max_evaluations", "cap on SLSQP objective evaluations (NLopt maxeval), >= 1", &max_evaluations},
      {"print_level", "0 silent, 1 one line per relaxation on stderr, 2 also every evaluation", &print_level},
  };
}

bool NloptRoundSettings::IsValid(std::string* why) const {
  if (!internal::CommonValid(time_limit_ms, threshold, threshold_sweep, why)) return false;
  NloptRelaxationSettings r = ToRelaxation(*this);
  return r.IsValid(why);
}

NloptRoundBackend::NloptRoundBackend(const Settings& settings) : settings_(settings) {}

solvers::Solution NloptRoundBackend::SolveValidated(const formulation::Instance& instance,
                                                    const solvers::SolveOptions& options,
                                                    const solvers::Deadline& deadline) {
  PipelineSettings pipeline;
  pipeline.threshold = settings_.threshold;
  pipeline.repair = settings_.repair;
  pipeline.consistent_sides = settings_.consistent_sides;
  pipeline.threshold_sweep = settings_.threshold_sweep;
  return RunRoundingPipeline(instance, MakeNloptEngine(ToRelaxation(settings_)), pipeline,
                             internal::MakeBudget(settings_.time_limit_ms, options, deadline));
}

}  // namespace overtake::rounding
