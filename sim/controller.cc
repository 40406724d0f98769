#include "sim/controller.h"

#include <algorithm>

namespace overtake::sim {

Decision FallbackDecision(const formulation::Instance& in, const ControlSettings& settings) {
  Decision d;
  d.fallback = true;
  d.target_speed = std::max(0.0, in.ego.v - settings.fallback_decel * in.dt);
  d.target_lane = in.ego.lane;
  if (in.ego.lane == formulation::kOncomingLane) {
    bool free = true;
    for (const formulation::Vehicle& p : in.vehicles) {
      if (p.lane != formulation::kOwnLane) continue;
      const double ahead = p.s[0] - p.length - in.ego.s;  // gap to p's rear when p is ahead
      const double behind = in.ego.s - in.ego.length - p.s[0];
      if (ahead < settings.fallback_return_gap && behind < settings.fallback_return_gap) free = false;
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
  } else {
    d = FallbackDecision(instance, settings_);
    previous_.erase(cav);
  }
  d.solution = std::move(solution);
  return d;
}

}  // namespace overtake::sim
