#include "sim/settings.h"

#include <algorithm>
#include <cmath>

#include "config/choice.h"
#include "formulation/time_grid.h"
#include "sim/choices.h"
#include "sim/vehicle_types.h"

namespace overtake::sim {

bool SimulationSettings::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(road.length > 100)) return fail("road.length: must be > 100 m");
  if (!(road.speed_limit > 0)) return fail("road.speed_limit: must be > 0");
  if (!(road.lane_width > 0)) return fail("road.lane_width: must be > 0");
  if (!(run.duration > 0)) return fail("sim.duration: must be > 0");
  if (!(run.warmup >= 0)) return fail("sim.warmup: must be >= 0");
  if (run.sight_needed_every < 0) return fail("sim.sight_needed_every: must be >= 0 (0: off)");
  if (!(run.step > 0 && run.step <= control.period)) return fail("sim.step: must be in (0, control.period]");
  if (!formulation::IsWholePeriods(control.period, run.step))
    return fail("control.period: must be a multiple of sim.step");
  if (!(traffic.flow >= 0)) return fail("traffic.flow: must be >= 0");
  if (!(traffic.penetration >= 0 && traffic.penetration <= 1)) return fail("traffic.penetration: must be in [0, 1]");
  if (!(traffic.hdv_speed > 0)) return fail("traffic.hdv_speed: must be > 0");
  if (!(traffic.hdv_sigma >= 0 && traffic.hdv_sigma <= 1)) return fail("traffic.hdv_sigma: must be in [0, 1]");
  if (!cav.IsValid(why) || !control.IsValid(why) || !faults.IsValid(why)) return false;
  return true;
}

SimulationSettings SettingsFromConfig(config::Config& c) {
  SimulationSettings s;
  RoadSettings& r = s.road;
  r.length = c.Number("road.length", r.length);
  r.speed_limit = c.Number("road.speed_limit", r.speed_limit);
  r.lane_width = c.Number("road.lane_width", r.lane_width);

  RunSettings& run = s.run;
  run.duration = c.Number("sim.duration", run.duration);
  run.warmup = c.Number("sim.warmup", run.warmup);
  run.step = c.Number("sim.step", run.step);
  run.seed = static_cast<std::uint64_t>(c.Integer("sim.seed", static_cast<int>(run.seed)));
  run.trajectory_interval = c.Number("sim.trajectory_interval", run.trajectory_interval);
  run.time_to_teleport = c.Number("sim.time_to_teleport", run.time_to_teleport);
  run.collision_action = c.String("sim.collision_action", run.collision_action);
  run.progress_interval = c.Number("sim.progress_interval", run.progress_interval);
  run.sumo_ssm = c.Boolean("sim.sumo_ssm", run.sumo_ssm);
  run.sight_needed_every = c.Integer("sim.sight_needed_every", run.sight_needed_every);
  // Each name once, in the order given; a name that is none of the outputs is a ConfigError
  // naming the key and listing the options.
  for (const std::string& name : c.StringList("sim.sumo_outputs", {})) {
    const SumoOutput output = config::ParseChoice<SumoOutput>(name, "sim.sumo_outputs");
    if (std::find(run.sumo_outputs.begin(), run.sumo_outputs.end(), output) == run.sumo_outputs.end())
      run.sumo_outputs.push_back(output);
  }

  TrafficSettings& t = s.traffic;
  t.flow = c.Number("traffic.flow", t.flow);
  t.penetration = c.Number("traffic.penetration", t.penetration);
  t.hdv_speed = c.Number("traffic.hdv_speed", t.hdv_speed);
  t.hdv_speed_dev = c.Number("traffic.hdv_speed_dev", t.hdv_speed_dev);
  t.hdv_sigma = c.Number("traffic.hdv_sigma", t.hdv_sigma);
  t.hdv_sigma_step = c.Number("traffic.hdv_sigma_step", t.hdv_sigma_step);
  t.hdv_calibration = c.Number("traffic.hdv_calibration", t.hdv_calibration);
  t.hdv_opposite_overtaking = c.Boolean("traffic.hdv_opposite_overtaking", t.hdv_opposite_overtaking);
  t.scenario = c.StringList("traffic.scenario", t.scenario);

  control::CavSettings& v = s.cav;
  v.mode = config::ReadChoice(c, "cav.mode", v.mode);
  v.sensor_range = c.Number("cav.sensor_range", v.sensor_range);
  v.half_width = c.Number("cav.half_width", v.half_width);
  v.max_observed = c.Integer("cav.max_observed", v.max_observed);
  v.sense_adjacent_follower = c.Boolean("cav.sense_adjacent_follower", v.sense_adjacent_follower);
  v.comm_range = c.Number("cav.comm_range", v.comm_range);
  v.v2v_delay = c.Number("cav.v2v_delay", v.v2v_delay);
  v.v2v_loss = c.Number("cav.v2v_loss", v.v2v_loss);
  v.memory = c.Integer("cav.memory", v.memory);
  v.length = c.Number("cav.length", v.length);
  v.track_timeout = c.Number("cav.track_timeout", v.track_timeout);
  v.unseen_speed = c.Number("cav.unseen_speed", v.unseen_speed);
  v.rear_covers = c.Boolean("cav.rear_covers", v.rear_covers);
  v.cover_memory = c.Number("cav.cover_memory", v.cover_memory);
  v.relay_hops = c.Integer("cav.relay_hops", v.relay_hops);
  v.known_return_gap = c.Boolean("cav.known_return_gap", v.known_return_gap);
  v.own_lane_memory = c.Boolean("cav.own_lane_memory", v.own_lane_memory);
  // The HDVs' top desired speed (Krauss never exceeds it): the fastest an unseen HDV can come.
  v.unseen_hdv_speed = c.Number("cav.unseen_hdv_speed", std::min(v.unseen_speed, HdvDesiredSpeed(t, 2.0)));
  // The rule's assumption (no vehicle overtakes its oncoming leader unseen) fails when HDVs overtake.
  v.unseen_behind_known = c.Boolean("cav.unseen_behind_known", v.unseen_behind_known) && !t.hdv_opposite_overtaking;
  v.share_plans = c.Boolean("v2v.share_plans", v.share_plans);
  v.plan_max_age = c.Number("v2v.plan_max_age", v.plan_max_age);

  control::ControlSettings& k = s.control;
  k.profile = config::ReadChoice(c, "control.profile", k.profile);
  k.horizon = c.Integer("control.horizon", k.horizon);
  k.period = c.Number("control.period", k.period);
  k.limits.v_max = c.Number("control.v_max", k.limits.v_max);
  k.limits.a_max = c.Number("control.a_max", k.limits.a_max);
  k.limits.a_min = c.Number("control.a_min", k.limits.a_min);
  k.weights.speed = c.Number("control.weights.speed", k.weights.speed);
  k.weights.lane = c.Number("control.weights.lane", k.weights.lane);
  k.weights.smooth = c.Number("control.weights.smooth", k.weights.smooth);
  k.margins.nominal = c.Number("control.margins.nominal", k.margins.nominal);
  k.margins.velocity = c.Number("control.margins.velocity", k.margins.velocity);
  k.margins.accel = c.Number("control.margins.accel", k.margins.accel);
  k.margins.lane = c.Number("control.margins.lane", k.margins.lane);
  k.time_limit_ms = c.Number("control.time_limit_ms", k.time_limit_ms);
  k.fallback_previous_plan = c.Boolean("control.fallback_previous_plan", k.fallback_previous_plan);
  k.fallback_margin_scale = c.Number("control.fallback_margin_scale", k.fallback_margin_scale);
  k.fallback_decel = c.Number("control.fallback_decel", k.fallback_decel);
  k.fallback_return_gap = c.Number("control.fallback_return_gap", k.fallback_return_gap);
  k.road_end_wall = c.Boolean("control.road_end_wall", k.road_end_wall);
  k.cautious_leaders = c.Boolean("control.cautious_leaders", k.cautious_leaders);
  k.queue_prediction = c.Boolean("control.queue_prediction", k.queue_prediction);
  k.halted_leader_block = c.Boolean("control.halted_leader_block", k.halted_leader_block);
  k.warm_start = c.Boolean("control.warm_start", k.warm_start);
  k.stay_decel = c.Number("control.stay_decel", k.stay_decel);
  k.pass_gain = c.Number("control.pass_gain", k.pass_gain);
  k.head_on_time = c.Number("control.head_on_time", k.head_on_time);
  k.pass_oncoming_accel = c.Number("control.pass_oncoming_accel", k.pass_oncoming_accel);
  k.emergency_head_on_s = c.Number("control.emergency_head_on_s", k.emergency_head_on_s);
  k.pull_out_cap = c.Boolean("control.pull_out_cap", k.pull_out_cap);
  k.complete_margin_scale = c.Number("control.complete_margin_scale", k.complete_margin_scale);
  k.seek_sight = c.Boolean("control.seek_sight", k.seek_sight);
  k.pass_rule = config::ReadChoice(c, "control.pass_rule", k.pass_rule);
  k.return_deadline = c.Boolean("control.return_deadline", k.return_deadline);
  k.contingency_unseen_hdv = c.Boolean("control.contingency_unseen_hdv", k.contingency_unseen_hdv);
  k.contingency_open_end = c.Boolean("control.contingency_open_end", k.contingency_open_end);
  k.seek_sight_gain = c.Number("control.seek_sight_gain", k.seek_sight_gain);
  control::SelectionLimits& sel = k.selection;
  const int oncoming_default = k.profile == control::Profile::kSafe ? 4 : sel.oncoming_leaders;
  sel.own_leaders = c.Integer("control.selection.own_leaders", sel.own_leaders);
  sel.own_followers = c.Integer("control.selection.own_followers", sel.own_followers);
  sel.oncoming_leaders = c.Integer("control.selection.oncoming_leaders", oncoming_default);
  sel.oncoming_followers = c.Integer("control.selection.oncoming_followers", sel.oncoming_followers);
  // H_a by profile (docs/decisions/sim.md, "Why passes fail"): the safe profile projects the slope
  // one step (its passes failed on the noise of a longer projection; its shield keeps the distance
  // to a braking leader), the paper's profile keeps the four its runs and tests were measured with.
  v.accel_horizon = c.Integer("cav.accel_horizon", k.profile == control::Profile::kSafe ? 1 : v.accel_horizon);
  control::SafetyModel& m = k.safety;
  m.ego_brake = c.Number("control.safety.ego_brake", -k.limits.a_min);
  m.leader_brake = c.Number("control.safety.leader_brake", m.leader_brake);
  m.min_gap = c.Number("control.safety.min_gap", m.min_gap);
  m.follower_tau = c.Number("control.safety.follower_tau", m.follower_tau);
  m.follower_decel = c.Number("control.safety.follower_decel", m.follower_decel);
  m.sim_step = s.run.step;

  FaultSettings& f = s.faults;
  f.solver_failure = c.Number("faults.solver_failure", f.solver_failure);
  f.solver_timeout = c.Number("faults.solver_timeout", f.solver_timeout);
  f.vehicle_removal = c.Number("faults.vehicle_removal", f.vehicle_removal);
  f.removal_range = c.Number("faults.removal_range", f.removal_range);
  f.lane_change_drop = c.Number("faults.lane_change_drop", f.lane_change_drop);

  std::string why;
  if (!s.IsValid(&why)) throw config::ConfigError(why);
  return s;
}

}  // namespace overtake::sim
