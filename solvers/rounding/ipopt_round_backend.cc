#include "solvers/rounding/ipopt_round_backend.h"

#include "solvers/rounding/ipopt_relaxation.h"

namespace overtake::rounding {

std::vector<solvers::SettingField> IpoptRoundSettings::Fields() {
  std::vector<solvers::SettingField> fields = CommonFields(&time_limit_ms, &pipeline);
  fields.insert(fields.end(), {
      {"tolerance", "Ipopt tol: desired scaled KKT error of the relaxation", &ipopt.tolerance},
      {"max_iterations", "Ipopt max_iter: interior-point iterations of the relaxation", &ipopt.max_iterations},
      {"print_level", "Ipopt print_level: 0 silent .. 12 verbose (process stdout)", &ipopt.print_level},
  });
  return fields;
}

bool IpoptRoundSettings::IsValid(std::string* why) const {
  using solvers::RejectSetting;
  if (!CommonValid(time_limit_ms, pipeline, why)) return false;
  if (!(ipopt.tolerance > 0.0)) return RejectSetting(why, "tolerance", "a number > 0", ipopt.tolerance);
  if (ipopt.max_iterations < 0) return RejectSetting(why, "max_iterations", "an integer >= 0", ipopt.max_iterations);
  if (ipopt.print_level < 0 || ipopt.print_level > 12)
    return RejectSetting(why, "print_level", "an integer in 0..12", ipopt.print_level);
  return ipopt.IsValid(why);  // the options without a key (always their valid defaults)
}

RelaxationEngine IpoptRoundSettings::MakeEngine() const { return MakeIpoptEngine(ipopt); }

}  // namespace overtake::rounding
