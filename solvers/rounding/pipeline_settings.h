// Settings of the relaxation-rounding pipeline (relaxation_rounding.h), one struct embedded in
// the settings of both rounding backends; its config keys are solver.<backend>.<field>.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "config/choice.h"
#include "solvers/qp/qp_settings.h"
#include "solvers/settings.h"

namespace overtake::rounding {

// When the threshold sweep runs: the roundings D_θ(j) = [D_relaxed(j) >= θ] for every distinct
// relaxed value θ > sweep_floor, each polished, the best feasible plan kept.
enum class ThresholdSweep {
  kOff,     // never
  kRepair,  // only as repair R1, when the rounding at `threshold` gives no feasible polish
  kAlways,  // always, with both side rules, the best of it and the rounding kept
};

}  // namespace overtake::rounding

template <>
struct overtake::config::ChoiceNames<overtake::rounding::ThresholdSweep> {
  using E = overtake::rounding::ThresholdSweep;
  static constexpr std::array<ChoiceOption<E>, 3> options{{
      {E::kOff, "off", "no sweep: the rounding at `threshold` and the repairs only"},
      {E::kRepair, "repair", "sweep every relaxed D value as threshold only as repair R1, when the rounding fails"},
      {E::kAlways, "always", "sweep always, with both side rules; the best plan is kept"},
  }};
};

namespace overtake::rounding {

struct PipelineSettings {
  double threshold = 0.5;  // D(j) rounds to 1 iff the relaxed D(j) >= threshold, in (0, 1]
  bool repair = true;      // run the repair steps when the rounded polish is infeasible
  ThresholdSweep threshold_sweep = ThresholdSweep::kAlways;  // when the threshold sweep runs
  double sweep_floor = 1e-3;  // relaxed D values at or below this count as 0 in the sweep
  // Side rule: false = sign of the relaxed gap at every step (the rule);
  // true = one side per maximal run of steps in p's lane (the run's first step decides,
  // the step-0 side when the run starts in the ego's initial lane).
  bool consistent_sides = true;
  // Side rule alternative for measurement: round the relaxed side binary z >= 0.5 instead.
  bool sides_from_binaries = false;
  qp::QpSettings polish;  // the active-set QP of the polish

  // The fields a config reaches: threshold, repair, threshold_sweep, consistent_sides.
  std::vector<solvers::SettingField> Fields();
  bool IsValid(std::string* why) const;
};

}  // namespace overtake::rounding
