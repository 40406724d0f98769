// Contingency passes (control.pass_rule = contingency, candidate_problems.h): a pass starts on a
// nominal plan only through an exit plan that shares its first step and is safe against the
// worst case; when the worst case closes the way on, the committed (worst-case) plan returns.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <string>

#include "control/candidate_problems.h"
#include "control/controller.h"
#include "control/needed_sight.h"
#include "formulation/feasibility.h"
#include "formulation/plan.h"
#include "solvers/registry.h"
#include "tests/control/scene_builders.h"

namespace overtake::control {
namespace {


Situation Scene(double ego_speed, double leader_speed, double z, double sight, int lane = formulation::kOwnLane) {
  return testing::BehindLeader(ego_speed, leader_speed, z, sight, lane);
}

// A known oncoming vehicle z m ahead at `speed` (selected, and its row after the leader's).
void AddOncoming(Situation& s, double z, double speed) {
  const VehicleState onc = testing::Veh("onc", kBackward, 100 + z, speed);
  s.selected.push_back(Selected{testing::TrackOf(onc, 0), formulation::kOncomingLane, 100 + z, z});
  formulation::Vehicle v;
  v.id = "onc";
  v.lane = formulation::kOncomingLane;
  v.length = 5;
  for (int j = 0; j <= s.instance.horizon; ++j) v.s.push_back(100 + z - speed * 0.5 * j), v.v.push_back(speed);
  s.instance.vehicles.push_back(v);
}

ControlSettings Contingency() {
  ControlSettings k;
  k.pass_rule = PassRule::kContingency;
  k.contingency_unseen_hdv = false;  // the nominal plan sees only the known traffic
  return k;
}

// The worst-case problem of the period the decision was made in (from either lane): back in the
// own lane by H against the unseen vehicle at the sight end and the known vehicles' errors.
formulation::Instance WorstCase(const Situation& s, const ControlSettings& k) {
  return WorstCaseProblem(s, k, CavSettings{});
}

// Closing in on a leader with too little sight to complete the pass against the worst case: the
// complete rule stays behind; the contingency rule pulls out within a few periods, each step
// through an exit plan that is safe against the worst case and, at this sight, returns behind
// the leader (completing ahead is what the worst case rules out).
TEST(Contingency, APassStartsOnlyBecauseTheReturnBehindStaysOpen) {
  std::unique_ptr<solvers::Backend> bnb = solvers::Create("bnb");
  const ControlSettings k = Contingency();
  Controller controller(solvers::Create("bnb"), k);
  Controller plain(solvers::Create("bnb"), ControlSettings{});
  double v = 14, z = 30;
  bool pulled_out = false;
  for (int period = 0; period < 6 && !pulled_out; ++period) {
    Situation s = Scene(v, 8, z, 0);
    const std::optional<NeededSight> need = MeasureNeededSight(s, ControlSettings{}, CavSettings{}, *bnb);
    ASSERT_TRUE(need && need->blocked == PassBlock::kNone);
    s.oncoming_sight = s.fast_sight = need->sight - 60;  // too short to complete against the worst case
    const Decision stays = plain.Decide("ego", s);
    EXPECT_EQ(stays.pass, PassOutcome::kInfeasible);
    EXPECT_EQ(stays.target_lane, formulation::kOwnLane);
    const Decision d = controller.Decide("ego", s);
    ASSERT_EQ(d.pass, PassOutcome::kApplied) << "period " << period;
    ASSERT_TRUE(d.contingent);
    const formulation::Plan& exit = d.solution.plan;
    EXPECT_DOUBLE_EQ(exit.u.front(), d.target_speed);
    EXPECT_TRUE(formulation::CheckFeasibility(WorstCase(s, k), exit).feasible);
    const std::vector<double> ego = formulation::EgoPositions(s.instance, exit.u);
    EXPECT_EQ(exit.lane.back(), formulation::kOwnLane);
    EXPECT_LT(ego.back(), s.instance.vehicles.front().s.back() - s.instance.vehicles.front().length);
    pulled_out = d.target_lane == formulation::kOncomingLane;
    z += 0.5 * 8 - 0.5 * (v + d.target_speed) / 2;  // one period on
    v = d.target_speed;
  }
  EXPECT_TRUE(pulled_out);
}

TEST(Contingency, AnOncomingVehicleAppearingLeavesTheReturnWhichTheControllerTakes) {
  const ControlSettings k = Contingency();
  // In the oncoming lane beside the leader's rear, and an oncoming vehicle appears 120 m ahead
  // at 15 m/s: completing ahead is out, a return behind the leader is the only safe plan. The
  // controller takes one (contingent or committed), safe against the worst case.
  Situation s = Scene(11, 8, 8, 400, formulation::kOncomingLane);
  AddOncoming(s, 120, 15);
  Controller controller(solvers::Create("bnb"), k);
  const Decision d = controller.Decide("ego", s);
  ASSERT_EQ(d.fallback, FallbackKind::kNone);
  EXPECT_EQ(d.plan, PlanKind::kCommitted);
  const formulation::Plan& back = d.solution.plan;
  EXPECT_TRUE(formulation::CheckFeasibility(CommittedProblem(s, k, CavSettings{}), back).feasible);
  const std::vector<double> ego = formulation::EgoPositions(s.instance, back.u);
  EXPECT_EQ(back.lane.back(), formulation::kOwnLane);
  EXPECT_LT(ego.back(), s.instance.vehicles.front().s.back());  // behind the leader
}

// The last step in the oncoming lane of a plan (0: none).
int LastOncomingStep(const formulation::Plan& plan) {
  int last = 0;
  for (int j = 0; j < static_cast<int>(plan.lane.size()); ++j)
    if (plan.lane[j] == formulation::kOncomingLane) last = j + 1;
  return last;
}

// control.return_deadline: in the oncoming lane the plan is back in the own lane by the step the
// pass was planned to end at (H - k at the k-th decision there), as long as such a plan exists;
// back in the own lane the count starts again.
TEST(ReturnDeadline, TheReturnIsDueWhereThePassWasPlannedToEnd) {
  ControlSettings k;
  k.return_deadline = true;
  // Beside the first of a queue of ten at 8 m/s, bumper to bumper (1 m gaps), the road clear: the committed
  // optimum passes the whole queue, late in the horizon.
  Situation s = Scene(11, 8, 8, 1500, formulation::kOncomingLane);
  for (int q = 1; q <= 9; ++q) {
    formulation::Vehicle v = s.instance.vehicles.front();
    v.id = "queue" + std::to_string(q);
    for (double& x : v.s) x += 6.0 * q;
    s.instance.vehicles.push_back(v);
  }
  const int H = s.instance.horizon;
  const int free_return = LastOncomingStep(solvers::Create("bnb")->Solve(CommittedProblem(s, k, CavSettings{})).plan);
  ASSERT_GT(free_return, 8) << "the scene does not need the deadline";
  Controller controller(solvers::Create("bnb"), k);
  bool bound = false;
  for (int decision = 1; decision <= 12; ++decision) {
    const Decision d = controller.Decide("ego", s);
    ASSERT_EQ(d.fallback, FallbackKind::kNone) << "decision " << decision;
    const int due = std::max(1, H - decision);
    EXPECT_LT(LastOncomingStep(d.solution.plan), due) << "decision " << decision;
    EXPECT_TRUE(formulation::CheckFeasibility(CommittedProblem(s, k, CavSettings{}), d.solution.plan).feasible);
    bound = bound || due <= free_return;
  }
  EXPECT_TRUE(bound);
  controller.Decide("ego", Scene(11, 8, 30, 1500));  // a decision in the own lane
  EXPECT_EQ(LastOncomingStep(controller.Decide("ego", s).solution.plan), free_return);
}

// The invariant the argument rests on (docs/decisions/sim.md, "Contingency passes"): whatever the
// scene, a contingent decision applies a plan that is feasible for the worst-case problem of its
// period, so a safe continuation (its shifted tail) exists if the world keeps within the model.
TEST(Contingency, EveryContingentPlanIsSafeAgainstTheWorstCaseOnRandomScenes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> speed(5, 18), gap(12, 60), sight(60, 600), onc(40, 600), onc_v(0, 18);
  const ControlSettings k = Contingency();
  int contingent = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int lane = trial % 3 == 0 ? formulation::kOncomingLane : formulation::kOwnLane;
    Situation s = Scene(speed(rng), speed(rng) * 0.6, gap(rng), sight(rng), lane);
    if (trial % 2 == 0) AddOncoming(s, onc(rng), onc_v(rng));
    Controller controller(solvers::Create("bnb"), k);
    const Decision d = controller.Decide("ego", s);
    if (!d.contingent) continue;
    ++contingent;
    const formulation::Instance worst = WorstCase(s, k);
    EXPECT_TRUE(formulation::CheckFeasibility(worst, d.solution.plan).feasible) << "trial " << trial;
  }
  EXPECT_GT(contingent, 20);  // the property was put to the test
}

// control.contingency_open_end: the nominal problem keeps every row of the complete one but the
// two that end the pass by H (back in the own lane, ahead of the leader), from either lane; the
// worst case keeps its return by H.
TEST(Contingency, AnOpenEndedNominalPlanNeedNotBeBackByTheHorizon) {
  auto ids = [](const formulation::Instance& in) {
    std::vector<std::string> out;
    for (const formulation::Vehicle& v : in.vehicles) out.push_back(v.id);
    return out;
  };
  auto has = [](const std::vector<std::string>& v, const char* id) { return std::count(v.begin(), v.end(), id); };
  for (int lane : {formulation::kOwnLane, formulation::kOncomingLane}) {
    const Situation s = Scene(15, 10, lane == formulation::kOwnLane ? 25 : 5, 800, lane);
    ControlSettings k = Contingency();
    const std::vector<std::string> closed = ids(*NominalProblem(s, k, CavSettings{}));
    k.contingency_open_end = true;
    const std::vector<std::string> open = ids(*NominalProblem(s, k, CavSettings{}));
    EXPECT_EQ(has(closed, kReturnWallId), 1) << lane;
    EXPECT_EQ(has(open, kReturnWallId), 0) << lane;
    EXPECT_EQ(has(closed, kPassWallId), lane == formulation::kOwnLane ? 1 : 0) << lane;
    EXPECT_EQ(has(open, kPassWallId), 0) << lane;
    EXPECT_EQ(closed.size() - open.size(), static_cast<size_t>(lane == formulation::kOwnLane ? 2 : 1)) << lane;
    EXPECT_EQ(has(ids(WorstCaseProblem(s, k, CavSettings{})), kReturnWallId), 1) << lane;
  }
}

}  // namespace
}  // namespace overtake::control
