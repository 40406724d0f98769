// The problems the safe controller profile solves in one period, each an ordinary instance
// of the paper's problem with virtual obstacles (virtual_obstacles.h), so that every
// backend solves each exactly:
//   in the own lane:
//     stay: the oncoming lane closed at every step, own-lane margins shrunk to what the
//           stay-and-brake plan keeps (stay_plan.h): always feasible;
//     pass: the same own-lane data, back in the own lane at step H (D(H) = 0) and ahead of
//           the own-lane leader there: the oncoming lane is entered only on a plan that
//           completes the pass within the horizon (commitment);
//     both with an unseen oncoming vehicle at the end of the sight distance (AddUnseenOncoming);
//     the pass problem returns only into the known part of its own lane (cav.known_return_gap):
//     a standing body where the own-lane sight ends (CloseOwnLaneBeyond), so that a pass does
//     not aim at a gap a hidden vehicle fills (an abort once it is seen);
//     the pass problem also with the shield's pull-out limit in the plan (control.pull_out_cap):
//     u(1) <= MaxSafeSpeed behind the own-lane leader in either lane (CapFirstSpeed), since a
//     pull-out period keeps that stopping distance too (safety_shield.h), so that the plan
//     does not start a pass at a speed the shield then lowers (a doomed pass, an abort);
//     both keep an extra head-on time to oncoming vehicles (KeepHeadOnTime);
//     no pass problem while an opposite-direction vehicle is ahead in the own lane (one
//     overtaking towards the ego): it yields, so that two CAVs never pass towards each other
//     (each predicts the other to stay in its oncoming lane, and the first one out is left
//     with no own-lane gap to return to: a head-on standoff, measured at flow 4); with shared
//     plans, also while an opposite-direction CAV with right of way plans to come (OvertakerComing);
//     the pass problem also with every known oncoming vehicle (not predicted by a plan) predicted to close in faster,
//     ŝq(j) -= a (Ts j)²/2, v̂q(j) += a Ts j (a = pass_oncoming_accel): a pass is started
//     only with room for the prediction errors that accumulate while it runs, so that the
//     committed problem of the next periods stays feasible (decisive, not chattering);
//   in the oncoming lane:
//     committed: the paper's instance with D(H) = 0: a plan back in the own lane (ahead
//           or behind) within the horizon, with the unseen oncoming vehicle; the paper's
//           instance itself if there is none.
//     completing (control.complete_margin_scale < 1, only when the committed plan returns
//           behind the leader the pass started behind): the committed problem ahead of that
//           leader at H, with the own-lane margins scaled (CompletingProblem).
#pragma once

#include <optional>

#include "control/settings.h"
#include "control/situation.h"
#include "formulation/instance.h"

namespace overtake::control {

inline constexpr const char* kStayWallId = "stay_in_lane";
inline constexpr const char* kReturnWallId = "back_by_horizon";
inline constexpr const char* kPassWallId = "ahead_of_leader";
inline constexpr const char* kUnseenId = "unseen_oncoming";
inline constexpr const char* kPullOutCapId = "pull_out_speed_cap";
inline constexpr const char* kUnknownOwnLaneId = "own_lane_unknown";
inline constexpr const char* kSightSeekingCapId = "sight_seeking_cap";

struct OwnLaneProblems {
  formulation::Instance stay;
  std::optional<formulation::Instance> pass;  // none without a same-direction own-lane leader, or
                                              // while an overtaker comes towards the ego (it yields)
  int shrunk_rows = 0;                         // own-lane rows moved by ShrinkOwnLaneMargins
};

// For a CAV in its own lane (situation.instance.ego.lane == 0).
OwnLaneProblems OwnLaneProblemsOf(const Situation& situation, const ControlSettings& settings,
                                  const CavSettings& cav);

// For a CAV in the oncoming lane: the instance with D(H) = 0.
formulation::Instance CommittedProblem(const Situation& situation, const ControlSettings& settings,
                                       const CavSettings& cav);

// control.complete_margin_scale < 1, in the oncoming lane: the committed problem with the
// return ahead of the known own-lane vehicles made easier and the return ahead of `leader`
// (its row in the instance) required: each such vehicle's row moved back by (1 - scale) mp(j),
// so that ahead of it the ego needs Lp + scale mp(j) and behind it Lp + (2 - scale) mp(j).
// The oncoming side (the unseen vehicle, the head-on time) is the committed problem's.
formulation::Instance CompletingProblem(const Situation& situation, const ControlSettings& settings,
                                        const CavSettings& cav, int leader);

// control.pass_rule = contingency (docs/decisions/sim.md, "Contingency passes"):
//   nominal: the pass problem (own lane) or the committed problem (oncoming lane) with the
//     unseen oncoming vehicle an HDV at cav.unseen_hdv_speed beyond the sight: the completion a
//     pass aims at, in the world as it probably is (nullopt in the own lane without a pass problem);
//   worst case: back in the own lane by H, ahead of the leader or behind it (the committed
//     problem, from either lane: the unseen vehicle of AddUnseenVehicle, the known oncoming
//     vehicles closing in faster as in the pass problem, the own-lane ones not predicted by a
//     plan erring the same way (InflateOwnLane), the head-on time; own-lane margins
//     shrunk as in the stay problem when starting there): what a safe exit must be feasible for
//     (contingency.h).
std::optional<formulation::Instance> NominalProblem(const Situation& situation, const ControlSettings& settings,
                                                    const CavSettings& cav);
formulation::Instance WorstCaseProblem(const Situation& situation, const ControlSettings& settings,
                                       const CavSettings& cav);

// The known oncoming vehicles of `situation` in `instance` closing in faster by `accel` (m/s²);
// not those predicted by their shared plan (their sender plans around the ego's plan).
void InflateOncoming(const Situation& situation, double accel, formulation::Instance& instance);

// The known own-lane, same-direction vehicles of `situation` (not predicted by a plan) in
// `instance` erring towards the ego by `accel` (m/s²): leaders ahead ŝp(j) -= a (Ts j)²/2 and
// v̂p(j) -= a Ts j (never backing up, never below 0), followers behind ŝp(j) += a (Ts j)²/2 and
// v̂p(j) += a Ts j: a return between them must leave room for their prediction errors.
void InflateOwnLane(const Situation& situation, double accel, formulation::Instance& instance);

// Head-on time: every oncoming vehicle of `instance` (in the oncoming lane, ahead of the ego
// and closing in over the horizon; or the unseen body) gets T (max_j v̂q(j) + v̄) of extra length on the side facing the ego, so that the
// paper's margin M0 + ... + (Ml/v̄)(u + v̂q) grows by at least T times the closing speed
// (u <= v̄): in the oncoming lane the ego keeps a time-to-collision of T more than the
// paper's Ml/v̄ (0.5 s). Its reference point ŝq (the far end) stays, so no row changes side:
// moving ŝq instead would carry a close oncoming vehicle to the ego's far side, where (C4)
// reads "already passed" (a head-on collision in the first step, measured at flow 8).
void KeepHeadOnTime(double time, formulation::Instance& instance);

// True when an opposite-direction vehicle is ahead of the ego in its own lane: one whose
// plan is not shared, now; or (v2v.share_plans, right of way) an opposite-direction CAV
// whose plan has right of way over the ego's (HasRightOfWay) and drives in the ego's own lane
// ahead of it, within the ego's reach v̄ Ts H, at some step of the horizon. A same-direction
// CAV's plan never makes the ego yield: its pass problem holds that plan (a platoon overtake
// goes where the gaps allow).
bool OvertakerComing(const Situation& situation);

// The vehicle of `instance` that an unseen oncoming vehicle stays behind (cav.unseen_behind_known):
// the farthest selected opposite-direction vehicle ahead in the oncoming lane whose near end lies
// within the sight (nothing unknown is between it and the ego, and in a lane nobody overtakes
// unseen, nothing behind it gets ahead of it); nullptr when there is none.
const formulation::Vehicle* UnseenBound(const Situation& situation, const formulation::Instance& instance);

// Adds the unseen oncoming vehicle of `situation` to `instance`, unless the sight is unlimited.
// With cav.unseen_behind_known it is held behind UnseenBound; without, it is left out when the
// sight ends at a known oncoming vehicle's far end (which then is the nearest threat).
void AddUnseenVehicle(const Situation& situation, const CavSettings& cav, formulation::Instance& instance);

}  // namespace overtake::control
