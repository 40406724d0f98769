#include "control/plan_prediction.h"

#include <cmath>

#include "control/virtual_obstacles.h"

namespace overtake::control {

bool FitsInstance(const SharedPlan& plan, int horizon, double dt) {
  return !plan.Retracted() && plan.Horizon() == horizon && std::fabs(plan.dt - dt) < 1e-9;
}

namespace {

int LaneInFrame(const Frame& frame, int physical_lane) { return physical_lane == frame.dir ? 0 : 1; }

}  // namespace

double PlannedReference(const SharedPlan& plan, const Frame& frame, int j) {
  VehicleState at;
  at.dir = plan.dir;
  at.x = plan.x[j];
  at.length = plan.length;
  return frame.Reference(at);
}

bool PresentIn(const SharedPlan& plan, const Frame& frame, int lane, int j) {
  if (LaneInFrame(frame, plan.lane[j]) == lane) return true;
  return j < plan.Horizon() && LaneInFrame(frame, plan.lane[j + 1]) == lane;
}

std::optional<formulation::Vehicle> PlannedVehicle(const SharedPlan& plan, const Frame& frame, int lane,
                                                   const formulation::Instance& in) {
  formulation::Vehicle v;
  v.id = plan.sender;
  v.lane = lane;
  v.length = plan.length;
  bool visits = false;
  for (int j = 0; j <= in.horizon; ++j) {
    const bool present = PresentIn(plan, frame, lane, j);
    visits |= present;
    v.s.push_back(present ? PlannedReference(plan, frame, j) : InertPosition(in));
    v.v.push_back(plan.speed[j]);
  }
  if (!visits) return std::nullopt;
  return v;
}

void MarkPlanned(std::vector<Selected>& selected, const PlanMap& plans, const Frame& frame, int horizon, double dt) {
  for (Selected& c : selected) {
    auto it = plans.find(c.track.state.id);
    c.planned = it != plans.end() && FitsInstance(it->second, horizon, dt) && PresentIn(it->second, frame, c.lane, 0);
  }
}

bool HasRightOfWay(const SharedPlan& plan, double own_claim, const std::string& own_id) {
  if (plan.claim_time == kNoClaim) return false;  // a plan back in its lane from step 1 claims nothing
  if (plan.claim_time != own_claim) return plan.claim_time < own_claim;
  return plan.sender < own_id;
}

}  // namespace overtake::control
