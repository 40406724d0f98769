#include "solvers/rounding/pipeline_settings.h"

namespace overtake::rounding {

std::vector<solvers::SettingField> PipelineSettings::Fields() {
  return {
      {"threshold", "D(j) = 1 iff the relaxed D(j) >= threshold, in (0, 1]", &threshold},
      {"repair", "run repairs R1 (threshold sweep), R2 (keep lane), R3 (own lane from step t) when the rounding fails",
       &repair},
      {"threshold_sweep", "when every relaxed D value is tried as threshold (best plan kept)",
       config::ErasedChoice(&threshold_sweep)},
      {"consistent_sides", "one disjunction side per run of steps in a vehicle's lane instead of per step",
       &consistent_sides},
  };
}

bool PipelineSettings::IsValid(std::string* why) const {
  if (!(threshold > 0.0 && threshold <= 1.0)) return solvers::RejectSetting(why, "threshold", "a number in (0, 1]", threshold);
  if (!(sweep_floor >= 0.0 && sweep_floor < 1.0))
    return solvers::RejectSetting(why, "sweep_floor", "a number in [0, 1)", sweep_floor);
  std::string qp_why;
  if (!polish.IsValid(&qp_why)) return *why = "polish QP: " + qp_why, false;
  return true;
}

}  // namespace overtake::rounding
