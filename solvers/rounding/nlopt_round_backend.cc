#include "solvers/rounding/nlopt_round_backend.h"

namespace overtake::rounding {

std::vector<solvers::SettingField> NloptRoundSettings::Fields() {
  std::vector<solvers::SettingField> fields = CommonFields(&time_limit_ms, &pipeline);
  fields.insert(fields.end(), {
      {"ftol_rel", "SLSQP stops when |df| <= ftol_rel |f| (NLopt ftol_rel)", &relaxation.ftol_rel},
      {"xtol_rel", "SLSQP stops when |dx_i| <= xtol_rel |x_i| (NLopt xtol_rel)", &relaxation.xtol_rel},
      {"constraint_tolerance", "tolerance of each inequality row of the relaxation, row units (m, m/s)",
       &relaxation.constraint_tolerance},
      {"max_evaluations", "cap on SLSQP objective evaluations (NLopt maxeval), >= 1", &relaxation.max_evaluations},
      {"print_level", "0 silent, 1 one line per relaxation on stderr, 2 also every evaluation", &relaxation.print_level},
  });
  return fields;
}

bool NloptRoundSettings::IsValid(std::string* why) const {
  return CommonValid(time_limit_ms, pipeline, why) && relaxation.IsValid(why);
}

}  // namespace overtake::rounding
