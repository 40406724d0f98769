#include "solvers/rounding/nlopt_round_backend.h"

#include "solvers/rounding/backend_common.h"
#include "solvers/rounding/relaxation_rounding.h"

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
  std::vector<solvers::SettingField> fields = internal::CommonFields(&time_limit_ms, &pipeline);
  fields.insert(fields.end(), {
      {"ftol_rel", "SLSQP stops when |df| <= ftol_rel |f| (NLopt ftol_rel)", &ftol_rel},
      {"xtol_rel", "SLSQP stops when |dx_i| <= xtol_rel |x_i| (NLopt xtol_rel)", &xtol_rel},
      {"constraint_tolerance", "tolerance of each inequality row of the relaxation, row units (m, m/s)",
       &constraint_tolerance},
      {"max_evaluations", "cap on SLSQP objective evaluations (NLopt maxeval), >= 1", &max_evaluations},
      {"print_level", "0 silent, 1 one line per relaxation on stderr, 2 also every evaluation", &print_level},
  });
  return fields;
}

bool NloptRoundSettings::IsValid(std::string* why) const {
  if (!internal::CommonValid(time_limit_ms, pipeline, why)) return false;
  NloptRelaxationSettings r = ToRelaxation(*this);
  return r.IsValid(why);
}

solvers::Solution NloptRoundBackend::SolveValidated(const formulation::Instance& instance,
                                                    const solvers::SolveOptions& options,
                                                    const solvers::Deadline& deadline) {
  return RunRoundingPipeline(instance, MakeNloptEngine(ToRelaxation(settings_)), settings_.pipeline,
                             internal::MakeBudget(settings_.time_limit_ms, options, deadline));
}

}  // namespace overtake::rounding
