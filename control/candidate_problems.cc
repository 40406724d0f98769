#include "control/candidate_problems.h"

#include "control/stay_plan.h"
#include "control/virtual_obstacles.h"

namespace overtake::control {

OwnLaneProblems OwnLaneProblemsOf(const Situation& s, const ControlSettings& settings) {
  OwnLaneProblems out;
  formulation::Instance own = s.instance;
  out.shrunk_rows = ShrinkOwnLaneMargins(own, StayAndBrakePlan(own, settings.stay_decel));
  const int H = own.horizon;
  if (const Selected* leader = OwnLaneLeader(s)) {
    const int index = static_cast<int>(leader - s.selected.data());
    formulation::Instance pass = own;
    CloseOncomingLane(pass, H, H, kReturnWallId);
    ForbidOwnLaneBehind(pass, H, own.vehicles[index].s[H], kPassWallId);
    out.pass = std::move(pass);
  }
  out.stay = std::move(own);
  CloseOncomingLane(out.stay, 1, H, kStayWallId);
  return out;
}

formulation::Instance CommittedProblem(const formulation::Instance& instance) {
  formulation::Instance committed = instance;
  CloseOncomingLane(committed, committed.horizon, committed.horizon, kReturnWallId);
  return committed;
}

}  // namespace overtake::control
