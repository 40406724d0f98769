#include "control/contingency.h"

#include "control/candidate_problems.h"
#include "control/virtual_obstacles.h"
#include "formulation/feasibility.h"

namespace overtake::control {

formulation::Instance AfterFirstStep(const formulation::Instance& worst, double u1, int d1) {
  formulation::Instance next = worst;
  const int H = worst.horizon;
  next.ego.s = worst.ego.s + worst.dt * (worst.ego.v + u1) / 2;
  next.ego.v = u1;
  next.ego.lane = d1;
  for (formulation::Vehicle& v : next.vehicles) {
    for (int j = 0; j < H; ++j) v.s[j] = v.s[j + 1], v.v[j] = v.v[j + 1];
    v.s[H] = 2 * v.s[H - 1] - v.s[H - 2 >= 0 ? H - 2 : 0];  // the shifted ŝ(H) and ŝ(H - 1)
    v.v[H] = v.v[H - 1];
  }
  CloseOncomingLane(next, H - 1, H, kReturnWallId);
  return next;
}

std::optional<formulation::Plan> ExitPlan(const formulation::Instance& worst, const formulation::Plan& nominal,
                                          const solvers::Solution& exit) {
  if (!solvers::HasPlan(exit.status) || exit.plan.u.size() != nominal.u.size() || nominal.u.empty()) return std::nullopt;
  formulation::Plan plan;
  plan.u.push_back(nominal.u.front());
  plan.lane.push_back(nominal.lane.front());
  plan.u.insert(plan.u.end(), exit.plan.u.begin(), exit.plan.u.end() - 1);
  plan.lane.insert(plan.lane.end(), exit.plan.lane.begin(), exit.plan.lane.end() - 1);
  if (!formulation::CheckFeasibility(worst, plan).feasible) return std::nullopt;
  return plan;
}

}  // namespace overtake::control
