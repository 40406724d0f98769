#include "control/candidate_problems.h"

#include <algorithm>
#include <cmath>

#include "control/coverage.h"
#include "control/safe_distance.h"
#include "control/stay_plan.h"
#include "control/virtual_obstacles.h"

namespace overtake::control {

const formulation::Vehicle* UnseenBound(const Situation& s, const formulation::Instance& instance) {
  const formulation::Vehicle* bound = nullptr;
  double farthest = 0.0;
  const double known = std::min(s.oncoming_sight, s.fast_sight);  // nothing unknown of any kind before it
  for (int p = 0; p < SelectedRows(s, instance); ++p) {
    const Selected& c = s.selected[p];
    if (c.lane != formulation::kOncomingLane || c.track.state.dir == s.ego.dir) continue;
    // z is the far end (Frame::Reference); the near end z - L must lie within the sight.
    if (c.z >= farthest && c.z - c.track.state.length <= known + 1e-6)
      bound = &instance.vehicles[p], farthest = c.z;
  }
  return bound;
}

void AddUnseenVehicle(const Situation& s, const CavSettings& cav, formulation::Instance& instance) {
  if (!(s.oncoming_sight < kUnlimitedSight)) return;
  // Beyond the sight an unseen HDV; beyond the fast sight (CAVs known within V2V range), anything.
  const UnseenReach reach{s.oncoming_sight, cav.UnseenHdvSpeed(), s.fast_sight, cav.unseen_speed};
  if (cav.unseen_behind_known) {
    AddUnseenOncoming(instance, reach, kUnseenId, UnseenBound(s, instance));
    return;
  }
  for (const Selected& c : s.selected)
    if (c.lane == formulation::kOncomingLane && c.track.state.dir != s.ego.dir && std::abs(c.z - s.oncoming_sight) < 1.0)
      return;
  AddUnseenOncoming(instance, reach, kUnseenId);
}

void InflateOncoming(const Situation& s, double accel, formulation::Instance& instance) {
  for (int p = 0; p < SelectedRows(s, instance); ++p) {
    const Selected& c = s.selected[p];
    if (c.lane != formulation::kOncomingLane || c.track.state.dir == s.ego.dir || c.planned) continue;
    formulation::Vehicle& v = instance.vehicles[p];
    for (int j = 1; j <= instance.horizon; ++j) {
      const double t = instance.dt * j;
      v.s[j] -= accel * t * t / 2;
      v.v[j] += accel * t;
    }
  }
}

void InflateOwnLane(const Situation& s, double accel, formulation::Instance& instance) {
  for (int p = 0; p < SelectedRows(s, instance); ++p) {
    const Selected& c = s.selected[p];
    if (c.lane != formulation::kOwnLane || c.track.state.dir != s.ego.dir || c.planned) continue;
    formulation::Vehicle& v = instance.vehicles[p];
    const double sign = c.z >= 0 ? -1.0 : 1.0;  // a leader brakes harder, a follower accelerates
    for (int j = 1; j <= instance.horizon; ++j) {
      const double t = instance.dt * j;
      const double speed = std::max(0.0, v.v[j] + sign * accel * t);
      // A braking leader stops rather than backing up: ŝ never decreases.
      v.s[j] = std::max(v.s[j - 1], v.s[j] + sign * accel * t * t / 2);
      v.v[j] = speed;
    }
  }
}

void KeepHeadOnTime(double time, formulation::Instance& instance) {
  for (int p = 0; p < static_cast<int>(instance.vehicles.size()); ++p) {
    formulation::Vehicle& v = instance.vehicles[p];
    // Oncoming: in the oncoming lane, ahead, and coming closer over the horizon (over the
    // steps it stands in the lane: a planned vehicle may enter or leave it).
    const int first = FirstPresentStep(instance, v), last = LastPresentStep(instance, v);
    const bool oncoming = v.lane == formulation::kOncomingLane && first <= last && v.s[first] >= instance.ego.s &&
                          v.s[last] < v.s[first] && v.length < kWallLength;
    if (!oncoming && v.id != kUnseenId) continue;
    v.length += time * (*std::max_element(v.v.begin(), v.v.end()) + instance.limits.v_max);
  }
}

bool OvertakerComing(const Situation& s) {
  for (const Selected& c : s.selected)
    if (c.lane == formulation::kOwnLane && c.track.state.dir != s.ego.dir && c.z >= 0 && !c.planned) return true;
  const formulation::Instance& in = s.instance;
  const double reach = in.limits.v_max * in.dt * in.horizon;
  for (const auto& [id, plan] : s.plans) {
    if (plan.dir == s.ego.dir || !FitsInstance(plan, in.horizon, in.dt)) continue;
    if (!HasRightOfWay(plan, s.own_claim, s.ego.id)) continue;
    for (int j = 0; j <= in.horizon; ++j) {
      const double z = PlannedReference(plan, s.frame, j) - in.ego.s;
      if (PresentIn(plan, s.frame, formulation::kOwnLane, j) && z >= 0 && z <= reach) return true;
    }
  }
  return false;
}

OwnLaneProblems OwnLaneProblemsOf(const Situation& s, const ControlSettings& settings, const CavSettings& cav) {
  OwnLaneProblems out;
  formulation::Instance own = s.instance;
  out.shrunk_rows = ShrinkOwnLaneMargins(own, StayAndBrakePlan(own, settings.stay_decel));
  const int H = own.horizon;
  const Selected* leader = OwnLaneLeader(s);
  if (leader && !OvertakerComing(s)) {
    const int index = static_cast<int>(leader - s.selected.data());
    formulation::Instance pass = own;
    CloseOncomingLane(pass, H, H, kReturnWallId);
    ForbidOwnLaneBehind(pass, H, own.vehicles[index].s[H], kPassWallId);
    if (std::isfinite(s.own_lane_sight)) CloseOwnLaneBeyond(pass, own.ego.s + s.own_lane_sight, kUnknownOwnLaneId);
    if (settings.pull_out_cap) {
      const VehicleState& l = leader->track.state;
      const double gap = leader->s0 - l.length - s.frame.S(s.ego.x);
      CapFirstSpeed(pass, MaxSafeSpeed(gap, s.ego.speed, l.speed, settings.period, settings.safety), kPullOutCapId);
    }
    // Inflated first: an unseen vehicle held behind a known one follows its inflated prediction.
    InflateOncoming(s, settings.pass_oncoming_accel, pass);
    AddUnseenVehicle(s, cav, pass);
    KeepHeadOnTime(settings.head_on_time, pass);
    out.pass = std::move(pass);
  }
  out.stay = std::move(own);
  CloseOncomingLane(out.stay, 1, H, kStayWallId);
  return out;
}

formulation::Instance CommittedProblem(const Situation& s, const ControlSettings& settings, const CavSettings& cav) {
  formulation::Instance committed = s.instance;
  AddUnseenVehicle(s, cav, committed);
  KeepHeadOnTime(settings.head_on_time, committed);
  CloseOncomingLane(committed, committed.horizon, committed.horizon, kReturnWallId);
  return committed;
}

formulation::Instance CompletingProblem(const Situation& s, const ControlSettings& settings, const CavSettings& cav,
                                        int leader) {
  formulation::Instance completing = CommittedProblem(s, settings, cav);
  const double relief = 1 - settings.complete_margin_scale;
  for (int p = 0; p < SelectedRows(s, completing); ++p) {
    const Selected& c = s.selected[p];
    if (c.lane != formulation::kOwnLane || c.track.state.dir != s.ego.dir) continue;
    formulation::Vehicle& v = completing.vehicles[p];
    for (int j = 1; j <= completing.horizon; ++j) v.s[j] -= relief * completing.DataMargin(p, j);
  }
  ForbidOwnLaneBehind(completing, completing.horizon, completing.vehicles[leader].s[completing.horizon], kPassWallId);
  return completing;
}

std::optional<formulation::Instance> NominalProblem(const Situation& s, const ControlSettings& settings,
                                                    const CavSettings& cav) {
  Situation probable = s;
  probable.fast_sight = kUnlimitedSight;  // no unseen CAV: beyond the sight only HDVs, or nothing
  if (!settings.contingency_unseen_hdv) probable.oncoming_sight = kUnlimitedSight;
  CavSettings hdv = cav;
  hdv.unseen_speed = cav.UnseenHdvSpeed();
  std::optional<formulation::Instance> nominal = s.instance.ego.lane == formulation::kOwnLane
                                                      ? OwnLaneProblemsOf(probable, settings, hdv).pass
                                                      : CommittedProblem(probable, settings, hdv);
  if (nominal && settings.contingency_open_end) {
    RemoveObstacles(*nominal, kReturnWallId);
    RemoveObstacles(*nominal, kPassWallId);
  }
  return nominal;
}

formulation::Instance WorstCaseProblem(const Situation& s, const ControlSettings& settings, const CavSettings& cav) {
  formulation::Instance worst = s.instance;
  if (worst.ego.lane == formulation::kOwnLane) ShrinkOwnLaneMargins(worst, StayAndBrakePlan(worst, settings.stay_decel));
  InflateOncoming(s, settings.pass_oncoming_accel, worst);
  InflateOwnLane(s, settings.pass_oncoming_accel, worst);
  AddUnseenVehicle(s, cav, worst);
  KeepHeadOnTime(settings.head_on_time, worst);
  CloseOncomingLane(worst, worst.horizon, worst.horizon, kReturnWallId);
  return worst;
}

}  // namespace overtake::control
