// The safe profile's problems: virtual obstacles mean what they say (judged by the
// independent feasibility checker), the stay problem is always feasible, a pass plan ends
// ahead of the leader in the own lane, and the shield's distances.
#include <gtest/gtest.h>

#include <cmath>

#include "control/candidate_problems.h"
#include "control/coverage.h"
#include "control/safe_distance.h"
#include "control/safety_shield.h"
#include "control/stay_plan.h"
#include "control/virtual_obstacles.h"
#include "formulation/feasibility.h"
#include "solvers/registry.h"
#include "tests/control/scene_builders.h"
#include "tests/support/random_instance.h"

namespace overtake::control {
namespace {

using formulation::CheckFeasibility;
using formulation::Instance;
using formulation::Plan;

Plan Constant(const Instance& in, double u, int lane) {
  return Plan{std::vector<double>(in.horizon, u), std::vector<int>(in.horizon, lane)};
}

Instance Empty(double v0 = 10.0) {
  Instance in;
  in.horizon = 10;
  in.ego = {100, v0, formulation::kOwnLane, 5};
  return in;
}

TEST(VirtualObstacles, CapFirstSpeedBoundsUOneExactlyInEitherLane) {
  for (int lane : {formulation::kOwnLane, formulation::kOncomingLane}) {
    Instance in = Empty(10.0);
    CapFirstSpeed(in, 11.0, "cap");
    Plan plan = Constant(in, 11.0, lane);
    EXPECT_TRUE(CheckFeasibility(in, plan).feasible) << "lane " << lane;
    plan.u[0] = 11.0 + 1e-3;
    EXPECT_FALSE(CheckFeasibility(in, plan).feasible) << "lane " << lane;
    // Only step 1: a faster plan from step 2 on is untouched.
    plan.u.assign(in.horizon, 13.0);
    plan.u[0] = 11.0;
    EXPECT_TRUE(CheckFeasibility(in, plan).feasible) << "lane " << lane;
  }
}

TEST(VirtualObstacles, ClosedOncomingLaneForbidsExactlyItsSteps) {
  Instance in = Empty();
  CloseOncomingLane(in, 4, 6, "wall");
  Plan plan = Constant(in, 10, 0);
  EXPECT_TRUE(CheckFeasibility(in, plan).feasible);
  for (int j : {1, 2, 3, 7, 10}) {
    plan.lane.assign(in.horizon, 0);
    plan.lane[j - 1] = 1;
    EXPECT_TRUE(CheckFeasibility(in, plan).feasible) << "step " << j;
  }
  for (int j : {4, 5, 6}) {
    plan.lane.assign(in.horizon, 0);
    plan.lane[j - 1] = 1;
    EXPECT_FALSE(CheckFeasibility(in, plan).feasible) << "step " << j;
  }
}

TEST(VirtualObstacles, ForbidOwnLaneBehindLeavesOnlyAhead) {
  Instance in = Empty();
  ForbidOwnLaneBehind(in, 10, 180.0, "wall");
  // 10 m/s for 5 s from s0 = 100: s(10) = 150 < 180 in the own lane: forbidden.
  EXPECT_FALSE(CheckFeasibility(in, Constant(in, 10, 0)).feasible);
  // 20 m/s: s(10) = 100 + 5 * 15 + ... > 180: allowed; and in the oncoming lane at step 10 too.
  Plan fast = Constant(in, 20, 0);
  for (int j = 0; j < 4; ++j) fast.u[j] = 12 + 2 * j;
  EXPECT_TRUE(CheckFeasibility(in, fast).feasible) << CheckFeasibility(in, fast).message;
  EXPECT_TRUE(CheckFeasibility(in, Constant(in, 10, 1)).feasible);
}

TEST(VirtualObstacles, UnseenOncomingVehicleApproachesAtItsSpeed) {
  Instance in = Empty();
  AddUnseenOncoming(in, 100.0, 20.0, "unseen");
  const formulation::Vehicle& v = in.vehicles.back();
  EXPECT_DOUBLE_EQ(v.s[0], 200.0 + kWallLength);
  EXPECT_DOUBLE_EQ(v.s[3], 200.0 + kWallLength - 20.0 * 1.5);
  // Driving at it in the oncoming lane collides within the horizon; the own lane is free.
  EXPECT_FALSE(CheckFeasibility(in, Constant(in, 10, 1)).feasible);
  EXPECT_TRUE(CheckFeasibility(in, Constant(in, 10, 0)).feasible);
}

TEST(StayProblem, AlwaysFeasibleOnRandomOwnLaneScenes) {
  std::unique_ptr<solvers::Backend> bnb = solvers::Create("bnb");
  ControlSettings settings;
  int shrunk = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    test_support::RandomInstanceOptions options;
    options.ego_oncoming_probability = 0.0;
    Situation s;
    s.instance = test_support::RandomInstance(seed, options);
    if (s.instance.ego.lane != formulation::kOwnLane || s.instance.ego.v > s.instance.limits.v_max) continue;
    // A leader inside the paper's margin (a cut-in) in every third scene.
    if (seed % 3 == 0) {
      formulation::Vehicle cut;
      cut.lane = formulation::kOwnLane;
      cut.length = 5;
      for (int j = 0; j <= s.instance.horizon; ++j) {
        cut.s.push_back(s.instance.ego.s + 9.0 + 2.0 * s.instance.dt * j);
        cut.v.push_back(2.0);
      }
      s.instance.vehicles.push_back(cut);
    }
    const OwnLaneProblems problems = OwnLaneProblemsOf(s, settings, CavSettings{});
    shrunk += problems.shrunk_rows > 0;
    const Plan brake = StayAndBrakePlan(s.instance, settings.stay_decel);
    EXPECT_TRUE(CheckFeasibility(problems.stay, brake).feasible) << "seed " << seed;
    const solvers::Solution solution = bnb->Solve(problems.stay);
    ASSERT_TRUE(solvers::HasPlan(solution.status)) << "seed " << seed << ": " << solution.BriefReport();
    for (int lane : solution.plan.lane) EXPECT_EQ(lane, formulation::kOwnLane);
  }
  EXPECT_GT(shrunk, 50);  // the cut-in scenes did need shrunk margins
}

TEST(PassProblem, EndsBackInTheOwnLaneAheadOfTheLeader) {
  std::unique_ptr<solvers::Backend> bnb = solvers::Create("bnb");
  Situation s;
  s.ego = testing::Veh("ego", kForward, 100, 15, false, true);
  s.frame = Frame{kForward, 2000};
  const VehicleState lead = testing::Veh("lead", kForward, 125, 8);
  s.selected = {Selected{testing::TrackOf(lead, 0), formulation::kOwnLane, 125, 25}};
  s.instance = Empty(15);
  s.instance.horizon = 20;
  formulation::Vehicle v;
  v.lane = formulation::kOwnLane;
  for (int j = 0; j <= 20; ++j) v.s.push_back(125 + 8 * 0.5 * j), v.v.push_back(8);
  s.instance.vehicles = {v};
  const OwnLaneProblems problems = OwnLaneProblemsOf(s, ControlSettings{}, CavSettings{});
  ASSERT_TRUE(problems.pass.has_value());
  const solvers::Solution pass = bnb->Solve(*problems.pass);
  ASSERT_TRUE(solvers::HasPlan(pass.status)) << pass.BriefReport();
  EXPECT_EQ(pass.plan.lane.back(), formulation::kOwnLane);
  const std::vector<double> s_ego = formulation::EgoPositions(s.instance, pass.plan.u);
  EXPECT_GE(s_ego.back(), v.s.back() + v.length + s.instance.DataMargin(0, 20) - 1e-6);
  // With 40 m of sight and an unseen vehicle at 20 m/s there is no room to pass.
  s.oncoming_sight = 40;
  const OwnLaneProblems blind = OwnLaneProblemsOf(s, ControlSettings{}, CavSettings{});
  EXPECT_FALSE(solvers::HasPlan(bnb->Solve(*blind.pass).status));
}

TEST(CompletingProblem, MovesOwnLaneRowsBackByTheRelievedMarginAndRequiresTheReturnAhead) {
  std::unique_ptr<solvers::Backend> bnb = solvers::Create("bnb");
  ControlSettings settings;
  settings.complete_margin_scale = 0.7;
  // In the oncoming lane at 17 m/s, its front 1.5 m behind an 18 m/s leader's: over the 10 s
  // horizon it gains about 19 m on the leader (20 m/s from 0.75 s on), short of the
  // L + mp(H) = 5 + 14.5 m a return ahead needs, not of the 5 + 0.7 x 14.5 m.
  Situation s = testing::BehindLeader(17, 18, 1.5, 1000, formulation::kOncomingLane);
  const VehicleState onc = testing::Veh("onc", kBackward, 1500, 10);
  s.selected.push_back(Selected{testing::TrackOf(onc, 0), formulation::kOncomingLane, 1500, 1400});
  formulation::Vehicle q;
  q.lane = formulation::kOncomingLane;
  for (int j = 0; j <= 20; ++j) q.s.push_back(1500 - 10 * 0.5 * j), q.v.push_back(10);
  s.instance.vehicles.push_back(q);
  const Instance committed = CommittedProblem(s, settings, CavSettings{});
  const Instance completing = CompletingProblem(s, settings, CavSettings{}, 0);
  ASSERT_EQ(completing.vehicles.size(), committed.vehicles.size() + 1);  // + the wall ahead of the leader
  for (int j = 0; j <= 20; ++j) {
    EXPECT_NEAR(completing.vehicles[0].s[j], committed.vehicles[0].s[j] - (j > 0 ? 0.3 * committed.DataMargin(0, j) : 0), 1e-9);
    EXPECT_EQ(completing.vehicles[1].s[j], committed.vehicles[1].s[j]) << j;  // the oncoming row as it was
  }
  // With the full margins no plan completes the pass (the case the controller asks for this
  // problem in: the committed plan returns behind the leader).
  Instance full = committed;
  ForbidOwnLaneBehind(full, 20, committed.vehicles[0].s[20], kPassWallId);
  EXPECT_EQ(bnb->Solve(full).status, solvers::Status::kInfeasible);
  const solvers::Solution behind = bnb->Solve(committed);
  ASSERT_TRUE(solvers::HasPlan(behind.status));
  EXPECT_LT(formulation::EgoPositions(committed, behind.plan.u).back(), committed.vehicles[0].s[20]);
  // With the scaled margins it does: back in the own lane ahead of the leader with at least the
  // scaled clearance to the real row.
  const solvers::Solution plan = bnb->Solve(completing);
  ASSERT_TRUE(solvers::HasPlan(plan.status)) << plan.BriefReport();
  EXPECT_EQ(plan.plan.lane.back(), formulation::kOwnLane);
  const std::vector<double> ego = formulation::EgoPositions(completing, plan.plan.u);
  EXPECT_GE(ego.back(), committed.vehicles[0].s[20] + committed.vehicles[0].length + 0.7 * committed.DataMargin(0, 20) - 1e-6);
}

TEST(SafeDistance, MaxSafeSpeedKeepsTheStopInvariant) {
  const SafetyModel m;
  for (double gap : {3.0, 10.0, 25.0, 60.0})
    for (double v0 : {0.0, 8.0, 15.0, 20.0})
      for (double vl : {0.0, 10.0, 20.0}) {
        const double u = MaxSafeSpeed(gap, v0, vl, 0.5, m);
        const double margin = gap + vl * vl / (2 * m.leader_brake) - 0.5 * (v0 + u) / 2 - u * u / (2 * m.ego_brake);
        if (u > 0) EXPECT_NEAR(margin, m.min_gap, 1e-9);
        else EXPECT_LE(gap + vl * vl / (2 * m.leader_brake) - 0.5 * v0 / 2, m.min_gap + 1e-9);
      }
}

TEST(SafeDistance, FollowerComfortGapGrowsWithClosingSpeed) {
  const SafetyModel m;
  EXPECT_GT(FollowerComfortGap(10, 5, m), FollowerComfortGap(10, 10, m));
  EXPECT_GT(FollowerComfortGap(10, 10, m), FollowerComfortGap(10, 15, m));
  EXPECT_DOUBLE_EQ(FollowerComfortGap(0, 10, m), m.min_gap);
}

TEST(SafeDistance, FollowerComfortGapByHand) {
  // Defaults τ = 1, b_f = 4.5, Δt = 0.1, b_e = 9, g_min = 2.5; v_f = 15, v_l = 10:
  // τ b_f = 4.5, v_f - b_f Δt + τ b_f = 15 - 0.45 + 4.5 = 19.05,
  // g = (19.05² - 4.5² - 10²·4.5/9) / (2·4.5) = (362.9025 - 20.25 - 50) / 9 = 32.516944..., + 2.5.
  const SafetyModel m;
  EXPECT_NEAR(FollowerComfortGap(15, 10, m), 292.6525 / 9 + 2.5, 1e-9);
  // v_f = 5, v_l = 15: 9.05² - 20.25 - 112.5 < 0, so only the standstill gap is left.
  EXPECT_DOUBLE_EQ(FollowerComfortGap(5, 15, m), 2.5);
}

constexpr double kUnseen = 20.0;  // cav.unseen_speed

TEST(SafetyShield, VetoesACutInAndCapsSpeedBehindASlowLeader) {
  ControlSettings settings;
  Situation s;
  s.frame = Frame{kForward, 2000};
  s.ego = testing::Veh("ego", kForward, 100, 8, true, true);  // in the oncoming lane at 8 m/s
  const VehicleState follower = testing::Veh("hdv", kForward, 92, 11);  // 3 m behind its rear, faster
  s.selected = {Selected{testing::TrackOf(follower, 0), formulation::kOwnLane, 92, -8}};
  double speed = 8;
  int lane = formulation::kOwnLane;
  EXPECT_TRUE(ApplySafetyShield(s, settings, kUnseen, speed, lane).change_vetoed);
  EXPECT_EQ(lane, formulation::kOncomingLane);
  // The same follower 40 m back: the return is allowed.
  s.selected[0].s0 = 55, s.selected[0].z = -45, s.selected[0].track.state.x = 55;
  lane = formulation::kOwnLane;
  EXPECT_FALSE(ApplySafetyShield(s, settings, kUnseen, speed, lane).change_vetoed);
  // In the own lane 6 m behind a standing vehicle at 15 m/s: capped to the hardest braking.
  s.ego = testing::Veh("ego", kForward, 100, 15, false, true);
  const VehicleState stopped = testing::Veh("stop", kForward, 111, 0);
  s.selected = {Selected{testing::TrackOf(stopped, 0), formulation::kOwnLane, 111, 11}};
  speed = 15, lane = formulation::kOwnLane;
  EXPECT_TRUE(ApplySafetyShield(s, settings, kUnseen, speed, lane).speed_capped);
  EXPECT_DOUBLE_EQ(speed, 15 + settings.limits.a_min * settings.period);
}

// In the oncoming lane, the unseen vehicle at the sight end is a head-on threat like a known one:
// closer than the emergency head-on time, the return takes the physically free gap that the
// follower's comfort gap would refuse. Ego at 8 m/s, the unseen vehicle at 20 m/s: closing 28 m/s,
// emergency within 2 s x 28 = 56 m of sight.
TEST(SafetyShield, UnseenVehicleAtTheSightEndWaivesTheComfortGap) {
  ControlSettings settings;
  ASSERT_DOUBLE_EQ(settings.emergency_head_on_s, 2.0);
  Situation s;
  s.frame = Frame{kForward, 2000};
  s.ego = testing::Veh("ego", kForward, 100, 8, true, true);
  const VehicleState follower = testing::Veh("hdv", kForward, 92, 11);  // 3 m behind, faster: no comfort gap
  s.selected = {Selected{testing::TrackOf(follower, 0), formulation::kOwnLane, 92, -8}};
  auto vetoed_at_sight = [&](double sight) {
    s.oncoming_sight = s.fast_sight = sight;
    double speed = 8;
    int lane = formulation::kOwnLane;
    return ApplySafetyShield(s, settings, kUnseen, speed, lane).change_vetoed;
  };
  EXPECT_TRUE(vetoed_at_sight(60));
  EXPECT_FALSE(vetoed_at_sight(50));
  // With everything known (unlimited sight), nothing unseen waives it.
  EXPECT_TRUE(vetoed_at_sight(kUnlimitedSight));
  // A physically blocked gap stays refused, emergency or not.
  s.selected[0].s0 = 96, s.selected[0].z = -4, s.selected[0].track.state.x = 96;  // 1 m behind
  EXPECT_TRUE(vetoed_at_sight(10));
}

// A pull-out period: the change may never happen (SUMO refuses it), so u(1) keeps the stopping
// distance behind the own-lane leader as well. Ego at 15 m/s, its front 10 m behind the rear of a
// leader at 10 m/s (front at 115), the oncoming lane empty; commanded: 17 m/s into the oncoming lane.
// By hand (safe_distance.h, Ts 0.5, b_e = b_max = 9, g_min 2.5):
//   C = 10 + 10²/18 - 0.5·15/2 - 2.5 = 9.305556, u1 <= 9 (-0.25 + sqrt(0.0625 + 2 C / 9)) = 10.8863 (> 15 - 9·0.5).
TEST(SafetyShield, PullOutKeepsTheStoppingDistanceInTheOwnLane) {
  ControlSettings settings;
  Situation s;
  s.frame = Frame{kForward, 2000};
  s.ego = testing::Veh("ego", kForward, 100, 15, false, true);
  const VehicleState leader = testing::Veh("hdv", kForward, 115, 10);
  s.selected = {Selected{testing::TrackOf(leader, 0), formulation::kOwnLane, 115, 15}};
  double speed = 17;
  int lane = formulation::kOncomingLane;
  const ShieldOutcome out = ApplySafetyShield(s, settings, kUnseen, speed, lane);
  EXPECT_FALSE(out.change_vetoed);
  EXPECT_EQ(lane, formulation::kOncomingLane);
  EXPECT_TRUE(out.speed_capped);
  const double c = 10 + 100.0 / 18 - 0.5 * 15 / 2 - 2.5;
  EXPECT_NEAR(speed, 9 * (-0.25 + std::sqrt(0.0625 + 2 * c / 9)), 1e-9);
  EXPECT_NEAR(speed, 10.8863, 1e-4);
}

}  // namespace
}  // namespace overtake::control
