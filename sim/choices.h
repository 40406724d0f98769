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
  static constexpr std::array<ChoiceOption<control::FallbackKind>, 4> options{{
      {control::FallbackKind::kNone, "none", "the backend's plan was applied"},
      {control::FallbackKind::kPrevious, "previous", "the previous plan shifted by one period, still feasible"},
      {control::FallbackKind::kRelaxed, "relaxed", "re-solve with the margins scaled down"},
      {control::FallbackKind::kBrake, "brake", "the braking rule"},
  }};
};

template <>
struct ChoiceNames<control::PlanKind> {
  static constexpr std::array<ChoiceOption<control::PlanKind>, 5> options{{
      {control::PlanKind::kNone, "fallback", "no plan: a fallback decided"},
      {control::PlanKind::kPaper, "paper", "the paper's instance"},
      {control::PlanKind::kStay, "stay", "the stay problem (oncoming lane closed, own lane always feasible)"},
      {control::PlanKind::kPass, "pass", "the pass problem (back in the own lane, ahead of the leader, by H)"},
      {control::PlanKind::kCommitted, "committed", "in the oncoming lane: back in the own lane by H"},
  }};
};

template <>
struct ChoiceNames<control::PassOutcome> {
  static constexpr std::array<ChoiceOption<control::PassOutcome>, 9> options{{
      {control::PassOutcome::kNone, "", "the paper's profile: no pass problem"},
      {control::PassOutcome::kInOncomingLane, "in_oncoming_lane", "in the oncoming lane (passing or returning)"},
      {control::PassOutcome::kNoSlowerLeader, "no_slower_leader", "no same-direction own-lane leader slower than v_max - 1 m/s"},
      {control::PassOutcome::kYield, "yield", "no pass problem: an overtaker comes towards the CAV"},
      {control::PassOutcome::kInfeasible, "infeasible", "the pass problem was proven infeasible"},
      {control::PassOutcome::kUnsolved, "unsolved", "the pass problem was left without a plan by a limit"},
      {control::PassOutcome::kNotChosen, "not_chosen", "the pass plan did not beat staying by control.pass_gain"},
      {control::PassOutcome::kNoExit, "no_exit", "control.pass_rule = contingency: the pass plan's first step left no safe exit"},
      {control::PassOutcome::kApplied, "applied", "the pass plan was applied"},
  }};
};

template <>
struct ChoiceNames<control::PassBlock> {
  static constexpr std::array<ChoiceOption<control::PassBlock>, 3> options{{
      {control::PassBlock::kNone, "", "not sampled, or a sight would let the pass start"},
      {control::PassBlock::kOncoming, "oncoming", "the known oncoming vehicles block the pass (feasible without them)"},
      {control::PassBlock::kOwnLane, "own_lane", "the own lane blocks it (the queue, the gaps to return into, the horizon)"},
  }};
};

template <>
struct ChoiceNames<control::PassRule> {
  static constexpr std::array<ChoiceOption<control::PassRule>, 2> options{{
      {control::PassRule::kComplete, "complete",
       "a pass starts only on a plan that completes it against the worst case (complete-the-pass)"},
      {control::PassRule::kContingency, "contingency",
       "a pass starts and goes on while the first step of a plan completing it against unseen HDVs leaves a safe exit "
       "against the worst case"},
  }};
};

template <>
struct ChoiceNames<control::Profile> {
  static constexpr std::array<ChoiceOption<control::Profile>, 2> options{{
      {control::Profile::kSafe, "safe", "stay and pass problems with commitment, and the safety shield"},
      {control::Profile::kPaper, "paper", "the paper's controller: one MI-MPC solve, relaxed and braking fallbacks"},
  }};
};

}  // namespace overtake::config
