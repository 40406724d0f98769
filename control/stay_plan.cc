#include "control/stay_plan.h"

#include <algorithm>

#include "control/virtual_obstacles.h"

namespace overtake::control {

formulation::Plan StayAndBrakePlan(const formulation::Instance& in, double decel) {
  formulation::Plan plan;
  for (int j = 1; j <= in.horizon; ++j) {
    plan.u.push_back(std::clamp(in.ego.v - decel * in.dt * j, 0.0, in.limits.v_max));
    plan.lane.push_back(formulation::kOwnLane);
  }
  return plan;
}

int ShrinkOwnLaneMargins(formulation::Instance& in, const formulation::Plan& plan) {
  // A tiny slack keeps the moved row strictly inside the feasibility tolerance.
  constexpr double kSlack = 1e-6;
  const std::vector<double> s = formulation::EgoPositions(in, plan.u);
  int moved = 0;
  for (int p = 0; p < static_cast<int>(in.vehicles.size()); ++p) {
    formulation::Vehicle& veh = in.vehicles[p];
    if (veh.lane != formulation::kOwnLane) continue;
    // Ahead or behind where it first stands in the lane (a planned vehicle may enter it later).
    const int first = FirstPresentStep(in, veh);
    if (first > in.horizon) continue;
    const bool ahead = veh.s[first] >= s[first];
    for (int j = 1; j <= in.horizon; ++j) {
      if (IsInert(in, veh.s[j])) continue;
      const double clearance = in.Clearance(p, j) + kSlack;
      if (ahead && veh.s[j] - s[j] < clearance) {
        veh.s[j] = s[j] + clearance;
        ++moved;
      } else if (!ahead && s[j] - veh.s[j] < clearance) {
        veh.s[j] = s[j] - clearance;
        ++moved;
      }
    }
  }
  return moved;
}

}  // namespace overtake::control
