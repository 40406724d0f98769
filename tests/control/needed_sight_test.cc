// The sight a pass needs (control/needed_sight.h): the least sight at which the pass problem is
// feasible, to the resolution, whatever sight the CAV really has; none when no sight would do.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "control/candidate_problems.h"
#include "control/controller.h"
#include "control/coverage.h"
#include "control/needed_sight.h"
#include "solvers/registry.h"
#include "tests/control/scene_builders.h"

namespace overtake::control {
namespace {

constexpr double kRoad = 2000.0;

// The ego at x = 100 and `ego_speed`, its front z m behind a leader at `leader_speed`.
Situation BehindSlowLeader(double leader_speed = 8.0, double ego_speed = 15.0, double z = 25.0) {
  return testing::BehindLeader(ego_speed, leader_speed, z, kUnlimitedSight);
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

// Oncoming vehicles at 10 m/s every `spacing` m from 60 m ahead of the ego to the road end,
// known (selected, and rows of the instance in the same order).
void AddOncomingStream(Situation& s, double spacing) {
  for (double z = 60; 100 + z < kRoad; z += spacing) {
    const VehicleState onc = testing::Veh("onc" + std::to_string(static_cast<int>(z)), kBackward, 100 + z, 10);
    s.selected.push_back(Selected{testing::TrackOf(onc, 0), formulation::kOncomingLane, 100 + z, z});
  }
  // The instance rows follow the selected order: the leader first, then the stream.
  formulation::Vehicle lead = s.instance.vehicles.front();
  s.instance.vehicles = {lead};
  for (std::size_t p = 1; p < s.selected.size(); ++p) {
    formulation::Vehicle v;
    v.id = s.selected[p].track.state.id;
    v.lane = formulation::kOncomingLane;
    v.length = 5;
    for (int j = 0; j <= s.instance.horizon; ++j) v.s.push_back(s.selected[p].s0 - 10 * 0.5 * j), v.v.push_back(10);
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

TEST(NeededSight, NoneWithoutAPassProblem) {
  std::unique_ptr<solvers::Backend> bnb = solvers::Create("bnb");
  EXPECT_FALSE(MeasureNeededSight(BehindSlowLeader(19.5), ControlSettings{}, CavSettings{}, *bnb));
  Situation out = BehindSlowLeader();
  out.instance.ego.lane = formulation::kOncomingLane;  // in the oncoming lane there is no pass problem
  EXPECT_FALSE(MeasureNeededSight(out, ControlSettings{}, CavSettings{}, *bnb));
}

TEST(NeededSight, BlockedByTheOwnLaneOrByTheOncomingTraffic) {
  std::unique_ptr<solvers::Backend> bnb = solvers::Create("bnb");
  // A 360 m queue ahead of the leader: no sight makes the pass feasible within the horizon.
  Situation queue = BehindSlowLeader();
  AddQueue(queue, 60);
  const std::optional<NeededSight> q = MeasureNeededSight(queue, ControlSettings{}, CavSettings{}, *bnb);
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(q->blocked, PassBlock::kOwnLane);
  EXPECT_TRUE(std::isinf(q->sight));
  // A stream of oncoming vehicles 50 m apart: blocked by them, feasible without them.
  Situation stream = BehindSlowLeader();
  AddOncomingStream(stream, 50);
  const std::optional<NeededSight> o = MeasureNeededSight(stream, ControlSettings{}, CavSettings{}, *bnb);
  ASSERT_TRUE(o.has_value());
  EXPECT_EQ(o->blocked, PassBlock::kOncoming);
}

// Sight-seeking (control.seek_sight): u(1) <= v_leader + k (z - z*), floored at v0 - b_stay Ts / 2.
// Leader 8 m/s, z* = 42.19 m (150 x 0.9 / 3.2), k = 0.2 /s, Ts = 0.5, b_stay = 4.5.
TEST(SightSeeking, CapByHand) {
  ControlSettings settings;
  Situation s = BehindSlowLeader(8, 8, 40);
  s.full_view_gap = 150 * 0.9 / 3.2;
  EXPECT_NEAR(SightSeekingCap(s, settings), 8 + 0.2 * (40 - 150 * 0.9 / 3.2), 1e-9);  // 7.56
  s = BehindSlowLeader(8, 8, 25);
  s.full_view_gap = 150 * 0.9 / 3.2;
  EXPECT_DOUBLE_EQ(SightSeekingCap(s, settings), 8 - 4.5 * 0.5 / 2);  // the floor, 6.875
  s = BehindSlowLeader(8, 8, 60);
  s.full_view_gap = 150 * 0.9 / 3.2;
  EXPECT_NEAR(SightSeekingCap(s, settings), 8 + 0.2 * (60 - 150 * 0.9 / 3.2), 1e-9);  // closes in: 11.56
}

// The controller seeks sight only where the sight alone stops the pass, and then keeps u(1)
// under the cap; off, blocked, or with the pass feasible, it does not.
TEST(SightSeeking, OnlyWhereTheSightAloneStopsThePass) {
  ControlSettings settings;
  settings.profile = Profile::kSafe;
  settings.seek_sight = true;
  auto decide = [&](Situation s, const ControlSettings& k) {
    s.full_view_gap = 150 * 0.9 / 3.2;
    Controller controller(solvers::Create("bnb"), k);
    return std::pair{controller.Decide("ego", s), SightSeekingCap(s, k)};
  };
  Situation blind = BehindSlowLeader(8, 8, 35);
  blind.oncoming_sight = blind.fast_sight = 40;
  const auto [seeking, cap] = decide(blind, settings);
  EXPECT_TRUE(seeking.seeks_sight);
  EXPECT_EQ(seeking.pass, PassOutcome::kInfeasible);
  EXPECT_LE(seeking.target_speed, cap + 1e-6);
  ControlSettings off = settings;
  off.seek_sight = false;
  const auto [plain, unused] = decide(blind, off);
  EXPECT_FALSE(plain.seeks_sight);
  EXPECT_GT(plain.target_speed, cap + 0.1);  // without the cap it closes in on the leader
  Situation seeing = BehindSlowLeader(8, 8, 35);
  seeing.oncoming_sight = seeing.fast_sight = 1500;  // the pass is feasible: nothing to seek
  EXPECT_FALSE(decide(seeing, settings).first.seeks_sight);
  Situation blocked = BehindSlowLeader(8, 8, 35);
  AddQueue(blocked, 60);
  blocked.oncoming_sight = blocked.fast_sight = 40;  // no sight would let it pass
  EXPECT_FALSE(decide(blocked, settings).first.seeks_sight);
}

}  // namespace
}  // namespace overtake::control
