#include "control/safety_shield.h"

#include <algorithm>
#include <limits>


namespace overtake::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Bumper gaps from the ego to the nearest vehicles of one lane (its frame), with their speeds.
struct LaneGaps {
  double ahead = kInf, ahead_speed = 0;    // same-direction vehicle ahead: its rear - ego front
  double behind = kInf, behind_speed = 0;  // same-direction vehicle behind: ego rear - its front
  double head_on = kInf, head_on_speed = 0;  // opposite-direction vehicle ahead: front to front
};

LaneGaps GapsIn(const Situation& s, int lane) {
  LaneGaps g;
  const double ego_s = s.frame.S(s.ego.x);
  for (const Selected& c : s.selected) {
    if (c.lane != lane) continue;
    const VehicleState& v = c.track.state;
    if (v.dir == s.ego.dir) {
      const double ahead = c.s0 - v.length - ego_s;
      const double behind = ego_s - s.ego.length - c.s0;
      if (c.s0 >= ego_s && ahead < g.ahead) g.ahead = ahead, g.ahead_speed = v.speed;
      if (c.s0 < ego_s && behind < g.behind) g.behind = behind, g.behind_speed = v.speed;
    } else if (c.s0 - ego_s >= -s.ego.length && c.s0 - ego_s < g.head_on) {
      g.head_on = c.s0 - ego_s;
      g.head_on_speed = v.speed;
    }
  }
  return g;
}

// Whether an oncoming threat in the ego's lane is closer than the emergency head-on time: the
// nearest known oncoming vehicle, or an unseen one at the sight end (min(sight, fast sight)
// ahead, coming at unseen_speed), which stands for whatever enters at the road end too.
bool HeadOnEmergency(const Situation& s, const LaneGaps& here, double emergency_s, double unseen_speed) {
  const double v0 = s.ego.speed;
  if (here.head_on < kInf && here.head_on < (v0 + here.head_on_speed) * emergency_s) return true;
  if (s.frame.Lane(s.ego) != formulation::kOncomingLane) return false;
  const double sight = std::min(s.oncoming_sight, s.fast_sight);
  return sight < kInf && sight < (v0 + unseen_speed) * emergency_s;
}

}  // namespace

ShieldOutcome ApplySafetyShield(const Situation& s, const ControlSettings& settings, double unseen_speed,
                                double& target_speed, int& target_lane) {
  ShieldOutcome out;
  const SafetyModel& m = settings.safety;
  const double period = settings.period;
  const double a_min = settings.limits.a_min;
  const int lane = s.frame.Lane(s.ego);
  const double v0 = s.ego.speed;
  if (target_lane != lane) {
    const LaneGaps target = GapsIn(s, target_lane);
    bool free = target.ahead >= m.min_gap && target.behind >= m.min_gap;
    if (target_lane == formulation::kOwnLane) {
      const bool emergency = HeadOnEmergency(s, GapsIn(s, lane), settings.emergency_head_on_s, unseen_speed);
      const double speed = std::min(v0, target_speed);
      const bool comfortable = target.behind >= FollowerComfortGap(target.behind_speed, speed, m);
      free = free && (comfortable || emergency);
    }
    if (!free) {
      target_lane = lane;
      out.change_vetoed = true;
    }
  }
  const LaneGaps driven = GapsIn(s, target_lane);
  // An oncoming vehicle in the lane driven, closer than the emergency head-on time: brake
  // (RSS: in a head-on encounter both brake; the one in its own lane at the comfortable rate).
  const double closing = v0 + driven.head_on_speed;
  if (driven.head_on < kInf && driven.head_on < closing * settings.emergency_head_on_s) {
    const double brake = std::max(0.0, v0 - settings.fallback_decel * period);
    if (target_speed > brake) {
      target_speed = brake;
      out.speed_capped = true;
    }
  }
  // Stopping distance behind the same-direction leader of a lane, at the hardest braking if need be.
  auto keep_stopping_distance = [&](const LaneGaps& g) {
    if (!(g.ahead < kInf)) return;
    const double cap = MaxSafeSpeed(g.ahead, v0, g.ahead_speed, period, m);
    const double hardest = std::max(0.0, v0 + a_min * period);
    if (target_speed > cap + 1e-9) {
      target_speed = std::max(cap, hardest);
      out.speed_capped = true;
    }
  };
  keep_stopping_distance(driven);
  // A commanded change takes effect at the next SUMO step, or never when SUMO refuses it
  // (faults.lane_change_drop; lane_changes_refused): u(1) keeps the stopping distance behind
  // the leader of the lane the CAV is in as well.
  if (target_lane != lane) keep_stopping_distance(GapsIn(s, lane));
  return out;
}

}  // namespace overtake::control
