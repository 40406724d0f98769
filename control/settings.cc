#include "control/settings.h"

namespace overtake::control {
namespace {

bool Fail(std::string* why, const std::string& message) {
  if (why) *why = message;
  return false;
}

}  // namespace

bool CavSettings::IsValid(std::string* why) const {
  if (!(sensor_range > 0)) return Fail(why, "cav.sensor_range: must be > 0");
  if (!(half_width > 0)) return Fail(why, "cav.half_width: must be > 0");
  if (max_observed < 1) return Fail(why, "cav.max_observed: must be >= 1");
  if (!(comm_range >= 0)) return Fail(why, "cav.comm_range: must be >= 0");
  if (!(v2v_delay >= 0)) return Fail(why, "cav.v2v_delay: must be >= 0");
  if (!(v2v_loss >= 0 && v2v_loss <= 1)) return Fail(why, "cav.v2v_loss: must be in [0, 1]");
  if (memory < 1) return Fail(why, "cav.memory: must be >= 1");
  if (accel_horizon < 0) return Fail(why, "cav.accel_horizon: must be >= 0");
  if (!(length > 0)) return Fail(why, "cav.length: must be > 0");
  if (!(unseen_speed >= 0)) return Fail(why, "cav.unseen_speed: must be >= 0");
  if (!(unseen_hdv_speed >= 0)) return Fail(why, "cav.unseen_hdv_speed: must be >= 0");
  if (relay_hops < 0) return Fail(why, "cav.relay_hops: must be >= 0");
  if (!(cover_memory >= 0)) return Fail(why, "cav.cover_memory: must be >= 0 (s)");
  if (!(plan_max_age >= 0)) return Fail(why, "v2v.plan_max_age: must be >= 0 (s)");
  return true;
}

bool ControlSettings::IsValid(std::string* why) const {
  if (horizon < 1) return Fail(why, "control.horizon: must be >= 1");
  if (!(period > 0)) return Fail(why, "control.period: must be > 0");
  if (!(limits.v_max > 0)) return Fail(why, "control.v_max: must be > 0");
  if (!(limits.a_max > 0)) return Fail(why, "control.a_max: must be > 0");
  if (!(limits.a_min < 0)) return Fail(why, "control.a_min: must be < 0");
  if (!(time_limit_ms > 0)) return Fail(why, "control.time_limit_ms: must be > 0");
  if (!(fallback_margin_scale >= 0 && fallback_margin_scale <= 1))
    return Fail(why, "control.fallback_margin_scale: must be in [0, 1]");
  if (!(fallback_decel > 0)) return Fail(why, "control.fallback_decel: must be > 0");
  if (!(stay_decel > 0 && stay_decel <= -limits.a_min))
    return Fail(why, "control.stay_decel: must be in (0, -control.a_min]");
  if (selection.own_leaders < 0 || selection.own_followers < 0 || selection.oncoming_leaders < 0 ||
      selection.oncoming_followers < 0)
    return Fail(why, "control.selection: every count must be >= 0");
  if (!(pass_gain >= 0)) return Fail(why, "control.pass_gain: must be >= 0");
  if (!(seek_sight_gain > 0)) return Fail(why, "control.seek_sight_gain: must be > 0 (1/s)");
  if (!(head_on_time >= 0)) return Fail(why, "control.head_on_time: must be >= 0");
  if (!(pass_oncoming_accel >= 0)) return Fail(why, "control.pass_oncoming_accel: must be >= 0");
  if (!(complete_margin_scale > 0 && complete_margin_scale <= 1))
    return Fail(why, "control.complete_margin_scale: must be in (0, 1] (1: off)");
  if (!(emergency_head_on_s >= 0)) return Fail(why, "control.emergency_head_on_s: must be >= 0");
  if (!(safety.ego_brake > 0 && safety.leader_brake > 0 && safety.follower_decel > 0))
    return Fail(why, "control.safety: ego_brake, leader_brake and follower_decel must be > 0");
  if (!(safety.min_gap >= 0 && safety.follower_tau >= 0 && safety.sim_step > 0))
    return Fail(why, "control.safety: min_gap and follower_tau must be >= 0, sim_step > 0");
  return true;
}

}  // namespace overtake::control
