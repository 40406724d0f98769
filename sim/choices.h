// The config names of the controller's choice settings (config/choice.h). They live on the
// floor that reads configs; control/ itself knows only the enums.
#pragma once

#include <array>

#include "config/choice.h"
#include "control/controller.h"
#include "control/settings.h"

namespace overtake::config {

template <>
struct ChoiceNames<control::Mode> {
  static constexpr std::array<ChoiceOption<control::Mode>, 5> options{{
      {control::Mode::kSingle, "single", "MI-MPC on own sensors only (occlusion model)"},
      {control::Mode::kCooperative, "cooperative", "MI-MPC on own sensors and the tracks of CAVs within V2V range"},
      {control::Mode::kGlobal, "global", "MI-MPC on every vehicle of the road, no occlusion"},
      {control::Mode::kSumoLc2013, "sumo-lc2013", "baseline: SUMO vehicles overtaking with LC2013's opposite-lane logic"},
      {control::Mode::kNoOvertake, "no-overtake", "baseline: SUMO vehicles (Krauss) that stay in their lane"},
  }};
};

template <>
struct ChoiceNames<control::FallbackKind> {
  static constexpr std::array<ChoiceOption<control::FallbackKind>, 3> options{{
      {control::FallbackKind::kNone, "none", "the backend's plan was applied"},
      {control::FallbackKind::kRelaxed, "relaxed", "re-solve with the margins scaled down"},
      {control::FallbackKind::kBrake, "brake", "the braking rule"},
  }};
};

}  // namespace overtake::config
