#include "solvers/rounding/ipopt_round_backend.h"

#include "solvers/rounding/backend_common.h"
#include "solvers/rounding/ipopt_relaxation.h"
#include "solvers/rounding/relaxation_rounding.h"

namespace overtake::rounding {

std::vector<solvers::SettingField> IpoptRoundSettings::Fields() {
  std::vector<solvers::SettingField> fields = internal::CommonFields(&time_limit_ms, &pipeline);
  fields.insert(fields.end(), {
      {"tolerance", "Ipopt tol: desired scaled KKT error of the relaxation", &tolerance},
      {"max_iterations", "Ipopt max_iter: interior-point iterations of the relaxation", &max_iterations},
      {"print_level", "Ipopt print_level: 0 silent .. 12 verbose (process stdout)", &print_level},
  });
  return fields;
}

bool IpoptRoundSettings::IsValid(std::string* why) const {
  if (!internal::CommonValid(time_limit_ms, pipeline, why)) return false;
  if (!(tolerance > 0.0)) return solvers::RejectSetting(why, "tolerance", "a number > 0", tolerance);
  if (max_iterations < 0) return solvers::RejectSetting(why, "max_iterations", "an integer >= 0", max_iterations);
  if (print_level < 0 || print_level > 12)
    return solvers::RejectSetting(why, "print_level", "an integer in 0..12", print_level);
  return true;
}

solvers::Solution IpoptRoundBackend::SolveValidated(const formulation::Instance& instance,
                                                    const solvers::SolveOptions& options,
                                                    const solvers::Deadline& deadline) {
  nlp::IpoptQpSettings ipopt;
  ipopt.tolerance = settings_.tolerance;
  ipopt.max_iterations = settings_.max_iterations;
  ipopt.print_level = settings_.print_level;
  return RunRoundingPipeline(instance, MakeIpoptEngine(ipopt), settings_.pipeline,
                             internal::MakeBudget(settings_.time_limit_ms, options, deadline));
}

}  // namespace overtake::rounding
