// The sight a pass needs (control/needed_sight.h): the least sight at which the pass problem is
// feasible, to the resolution, whatever sight the CAV really has; none when no sight would do.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "control/candidate_problems.h"
#include "control/needed_sight.h"
#include "solvers/registry.h"
#include "tests/control/scene_builders.h"

namespace overtake::control {
namespace {

constexpr double kRoad = 2000.0;

// The ego at x = 100, 15 m/s, 25 m behind a leader at 8 m/s; the oncoming lane empty.
Situation BehindSlowLeader(double leader_speed = 8.0) {
  Situation s;
  s.ego = testing::Veh("ego", kForward, 100, 15, false, true);
  s.frame = Frame{kForward, kRoad};
  const VehicleState lead = testing::Veh("lead", kForward, 125, leader_speed);
  s.selected = {Selected{testing::TrackOf(lead, 0), formulation::kOwnLane, 125, 25}};
  s.instance.horizon = 20;
  s.instance.ego = {100, 15, formulation::kOwnLane, 5};
  formulation::Vehicle v;
  v.id = "lead";
  v.lane = formulation::kOwnLane;
  for (int j = 0; j <= 20; ++j) v.s.push_back(125 + leader_speed * 0.5 * j), v.v.push_back(leader_speed);
  s.instance.vehicles = {v};
  return s;
}

// `count` more own-lane vehicles ahead of the leader, bumper to bumper (1 m gaps), at its speed:
// a queue with no gap to return into.
void AddQueue(Situation& s, int count) {
  const formulation::Vehicle leader = s.instance.vehicles.front();
  for (int q = 1; q <= count; ++q) {
    formulation::Vehicle v = leader;
    v.id = "queue" + std::to_string(q);
    for (double& x : v.s) x += 6.0 * q;
    s.instance.vehicles.push_back(v);
  }
}

bool PassFeasible(Situation s, double sight, solvers::Backend& backend) {
  s.oncoming_sight = s.fast_sight = sight;
  const OwnLaneProblems own = OwnLaneProblemsOf(s, ControlSettings{}, CavSettings{});
  return own.pass && solvers::HasPlan(backend.Solve(*own.pass).status);
}

TEST(NeededSight, IsTheLeastFeasibleSightToTheResolution) {
  std::unique_ptr<solvers::Backend> bnb = solvers::Create("bnb");
  const Situation s = BehindSlowLeader();
  const std::optional<NeededSight> need = MeasureNeededSight(s, ControlSettings{}, CavSettings{}, *bnb, 5.0);
  ASSERT_TRUE(need.has_value());
  EXPECT_TRUE(PassFeasible(s, need->sight, *bnb));
  EXPECT_FALSE(PassFeasible(s, need->sight - 5.0, *bnb));
  // 40 m is too short for this pass (candidate_problems_test), the whole road is enough.
  EXPECT_GT(need->sight, 40.0);
  EXPECT_LT(need->sight, kRoad - 100);
  // One solve at the road end, then halvings of [0, 1900] down to 5 m: 1 + ceil(log2(1900 / 5)).
  EXPECT_EQ(need->solves, 1 + static_cast<int>(std::ceil(std::log2(1900.0 / 5.0))));
}

TEST(NeededSight, DoesNotDependOnTheSightTheCavHas) {
  std::unique_ptr<solvers::Backend> bnb = solvers::Create("bnb");
  Situation s = BehindSlowLeader();
  s.oncoming_sight = s.fast_sight = 40;
  const std::optional<NeededSight> blind = MeasureNeededSight(s, ControlSettings{}, CavSettings{}, *bnb);
  s.oncoming_sight = s.fast_sight = 1500;
  const std::optional<NeededSight> seeing = MeasureNeededSight(s, ControlSettings{}, CavSettings{}, *bnb);
  ASSERT_TRUE(blind && seeing);
  EXPECT_DOUBLE_EQ(blind->sight, seeing->sight);
}

TEST(NeededSight, GrowsWithTheLeadersSpeed) {
  std::unique_ptr<solvers::Backend> bnb = solvers::Create("bnb");
  const std::optional<NeededSight> slow = MeasureNeededSight(BehindSlowLeader(6), ControlSettings{}, CavSettings{}, *bnb);
  const std::optional<NeededSight> faster = MeasureNeededSight(BehindSlowLeader(11), ControlSettings{}, CavSettings{}, *bnb);
  ASSERT_TRUE(slow && faster);
  EXPECT_GT(faster->sight, slow->sight);
}

TEST(NeededSight, NoneWithoutASlowerLeaderOrWhenKnownTrafficBlocksThePass) {
  std::unique_ptr<solvers::Backend> bnb = solvers::Create("bnb");
  EXPECT_FALSE(MeasureNeededSight(BehindSlowLeader(19.5), ControlSettings{}, CavSettings{}, *bnb));
  // A 360 m queue ahead of the leader: no sight makes the pass feasible within the horizon.
  Situation blocked = BehindSlowLeader();
  AddQueue(blocked, 60);
  EXPECT_FALSE(MeasureNeededSight(blocked, ControlSettings{}, CavSettings{}, *bnb));
  // In the oncoming lane there is no pass problem.
  Situation out = BehindSlowLeader();
  out.instance.ego.lane = formulation::kOncomingLane;
  EXPECT_FALSE(MeasureNeededSight(out, ControlSettings{}, CavSettings{}, *bnb));
}

}  // namespace
}  // namespace overtake::control
