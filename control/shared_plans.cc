#include "control/shared_plans.h"

#include <algorithm>
#include <cmath>

#include "control/prediction.h"
#include "formulation/time_grid.h"

namespace overtake::control {

bool SharedPlan::UsesOncomingLane() const {
  for (size_t j = 1; j < lane.size(); ++j)
    if (lane[j] != dir) return true;
  return false;
}

SharedPlan EncodePlan(const VehicleState& cav, const std::vector<double>& u, const std::vector<int>& lanes,
                      double dt, double time) {
  SharedPlan p;
  p.sender = cav.id;
  p.time = time;
  p.dt = dt;
  p.dir = cav.dir;
  p.length = cav.length;
  p.speed.push_back(std::max(0.0, cav.speed));
  // A solver's u may sit a rounding error below 0; a predicted speed must be >= 0.
  for (double uj : u) p.speed.push_back(std::max(0.0, uj));
  p.x = PredictPositions(cav.x, DirSign(cav.dir), p.speed, dt);
  p.lane.push_back(PhysicalLane(cav));
  for (int d : lanes) p.lane.push_back(cav.dir ^ d);
  return p;
}

SharedPlan PlanAt(const SharedPlan& plan, double now) {
  const int k = static_cast<int>(formulation::WholePeriods(now - plan.time, plan.dt));
  if (plan.Retracted() || k <= 0) return plan;
  SharedPlan out = plan;
  out.time = plan.time + k * plan.dt;
  const int H = plan.Horizon();
  for (int j = 0; j <= H; ++j) {
    const int from = std::min(j + k, H);
    out.speed[j] = plan.speed[from];
    out.lane[j] = plan.lane[from];
    out.x[j] = plan.x[from] + DirSign(plan.dir) * plan.speed[H] * plan.dt * (j + k - from);
  }
  return out;
}

bool Usable(const SharedPlan& plan, double now, double max_age) {
  return !plan.Retracted() && formulation::AtOrBefore(now - plan.time, max_age);
}

void PlanChannel::Post(SharedPlan plan) {
  std::deque<SharedPlan>& sent = sent_[plan.sender];
  if (plan.UsesOncomingLane())
    plan.claim_time = !sent.empty() && sent.back().claim_time < kNoClaim ? sent.back().claim_time : plan.time;
  sent.push_back(std::move(plan));
  // A receiver needs the plans of the last delay_periods + 1 periods.
  while (static_cast<int>(sent.size()) > settings_.delay_periods + 2) sent.pop_front();
}

std::map<std::string, SharedPlan> PlanChannel::Deliver(const std::string& receiver, double receiver_x, double now,
                                                       double max_age) {
  Inbox& inbox = inboxes_[receiver];
  std::bernoulli_distribution lost(settings_.loss);
  for (const auto& [sender, sent] : sent_) {
    if (sender == receiver) continue;
    // The newest plan that has arrived by now: at least delay_periods old.
    auto arrived = [&](const SharedPlan& p) {
      return formulation::WholePeriods(now - p.time, period_) >= settings_.delay_periods;
    };
    auto it = std::find_if(sent.rbegin(), sent.rend(), arrived);
    if (it == sent.rend()) continue;
    auto tried = inbox.tried.find(sender);
    if (tried != inbox.tried.end() && tried->second >= it->time) continue;  // offered before
    inbox.tried[sender] = it->time;
    const double sender_x = it->Retracted() ? receiver_x : it->x.front();
    if (std::fabs(sender_x - receiver_x) > settings_.range) continue;
    if (counts_.Count(settings_.loss > 0 && lost(rng_))) continue;
    inbox.plans[sender] = *it;
  }
  std::map<std::string, SharedPlan> out;
  for (const auto& [sender, plan] : inbox.plans)
    if (Usable(plan, now, max_age)) out.emplace(sender, PlanAt(plan, now));
  return out;
}

double PlanChannel::ClaimOf(const std::string& cav) const {
  auto it = sent_.find(cav);
  return it == sent_.end() || it->second.empty() ? kNoClaim : it->second.back().claim_time;
}

void PlanChannel::Forget(const std::string& cav) {
  sent_.erase(cav);
  inboxes_.erase(cav);
  for (auto& [receiver, inbox] : inboxes_) {
    inbox.plans.erase(cav);
    inbox.tried.erase(cav);
  }
}

}  // namespace overtake::control
