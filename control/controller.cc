#include "control/controller.h"

#include <algorithm>

namespace overtake::control {

Decision FallbackDecision(const formulation::Instance& in, const ControlSettings& settings) {
  Decision d;
  d.fallback = FallbackKind::kBrake;
  // Brake at the fallback rate, or at the full rate |A_min| when a vehicle ahead in the
  // current lane is already inside its clearance Lp + mp(1).
  double decel = settings.fallback_decel;
  for (int p = 0; p < static_cast<int>(in.vehicles.size()); ++p) {
    const formulation::Vehicle& v = in.vehicles[p];
    const double z = v.s[0] - in.ego.s;
    // Full braking when braking at b would not stop before the vehicle's predicted stop:
    // gap < Clearance + v0²/(2b) - v̂p(0)²/(2|A_min|).
    const double need = in.Clearance(p, 1) + in.ego.v * in.ego.v / (2 * settings.fallback_decel) -
                        v.v[0] * v.v[0] / (2 * -in.limits.a_min);
    if (v.lane == in.ego.lane && z >= 0 && z < need) decel = std::max(decel, -in.limits.a_min);
  }
  d.target_speed = std::max(0.0, in.ego.v - decel * in.dt);
  d.target_lane = in.ego.lane;
  if (in.ego.lane == formulation::kOncomingLane) {
    bool free = true;
    for (const formulation::Vehicle& p : in.vehicles) {
      if (p.lane != formulation::kOwnLane) continue;
      const double ahead = p.s[0] - p.length - in.ego.s;  // gap to p's rear when p is ahead
      const double behind = in.ego.s - in.ego.length - p.s[0];
      // A follower needs its braking distance on top: gap >= g + max(0, v̂p(0) - v0)² / (2 b).
      const double closing = std::max(0.0, p.v[0] - in.ego.v);
      const double need_behind = settings.fallback_return_gap + closing * closing / (2 * settings.fallback_decel);
      // The CAV needs its own braking distance to a slower leader: ahead >= g + max(0, v0 - v̂p(0))² / (2 |A_min|).
      const double approach = std::max(0.0, in.ego.v - p.v[0]);
      const double need_ahead = settings.fallback_return_gap + approach * approach / (2 * -in.limits.a_min);
      if (ahead < need_ahead && behind < need_behind) free = false;
    }
    if (free) d.target_lane = formulation::kOwnLane;
  }
  return d;
}

formulation::Plan ShiftPlan(const formulation::Plan& plan) {
  formulation::Plan out = plan;
  if (plan.u.size() >= 2) {
    std::rotate(out.u.begin(), out.u.begin() + 1, out.u.end());
    out.u.back() = plan.u.back();
  }
  if (plan.lane.size() >= 2) {
    std::rotate(out.lane.begin(), out.lane.begin() + 1, out.lane.end());
    out.lane.back() = plan.lane.back();
  }
  return out;
}

Controller::Controller(std::unique_ptr<solvers::Backend> backend, ControlSettings settings)
    : backend_(std::move(backend)), settings_(settings) {}

Decision Controller::Decide(const std::string& cav, const formulation::Instance& instance) {
  solvers::SolveOptions options;
  options.time_limit_ms = settings_.time_limit_ms;
  formulation::Plan warm;
  auto it = previous_.find(cav);
  if (settings_.warm_start && it != previous_.end() && static_cast<int>(it->second.u.size()) == instance.horizon) {
    warm = ShiftPlan(it->second);
    options.warm_start = &warm;
  }
  solvers::Solution solution = backend_->Solve(instance, options);
  Decision d;
  if (solvers::HasPlan(solution.status) && !solution.plan.u.empty()) {
    d.target_speed = solution.plan.u.front();
    d.target_lane = solution.plan.lane.front();
    previous_[cav] = solution.plan;
    d.solution = std::move(solution);
    return d;
  }
  // Fallback stage 1: the same problem with every margin scaled by fallback_margin_scale.
  if (settings_.fallback_margin_scale > 0) {
    formulation::Instance relaxed = instance;
    relaxed.margins.nominal *= settings_.fallback_margin_scale;
    relaxed.margins.velocity *= settings_.fallback_margin_scale;
    relaxed.margins.accel *= settings_.fallback_margin_scale;
    relaxed.margins.lane *= settings_.fallback_margin_scale;
    solvers::SolveOptions cold;
    cold.time_limit_ms = settings_.time_limit_ms;
    solvers::Solution second = backend_->Solve(relaxed, cold);
    d.relaxed_solution = second;
    if (solvers::HasPlan(second.status) && !second.plan.u.empty()) {
      d.fallback = FallbackKind::kRelaxed;
      d.target_lane = second.plan.lane.front();
      // Staying in the own lane, the relaxed plan must not close in further: u(1) <= v0.
      d.target_speed = instance.ego.lane == formulation::kOwnLane && d.target_lane == formulation::kOwnLane
                           ? std::min(second.plan.u.front(), instance.ego.v)
                           : second.plan.u.front();
      previous_.erase(cav);
      d.solution = std::move(solution);
      return d;
    }
  }
  // Fallback stage 2: the braking rule.
  Decision f = FallbackDecision(instance, settings_);
  f.relaxed_solution = std::move(d.relaxed_solution);
  f.solution = std::move(solution);
  previous_.erase(cav);
  return f;
}

}  // namespace overtake::control
