// CheckFeasibility on hand-computed cases: one per constraint, the disjunction's sides,
// the ego-speed term of (C4), tolerance and malformed plans.
#include "formulation/feasibility.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/scenes.h"

namespace overtake::formulation {
namespace {

using test_support::ConstantPlan;
using test_support::ConstantSpeedVehicle;
using test_support::EmptyRoad;
using ::testing::HasSubstr;

void ExpectViolation(const FeasibilityReport& r, const char* constraint, int vehicle, int step, double amount) {
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.constraint, constraint);
  EXPECT_EQ(r.vehicle, vehicle);
  EXPECT_EQ(r.step, step);
  if (std::isinf(amount)) EXPECT_EQ(r.worst_violation, amount);
  else EXPECT_NEAR(r.worst_violation, amount, 1e-12);
}

TEST(FeasibilityTest, CruisingOnAnEmptyRoadIsFeasible) {
  const FeasibilityReport r = CheckFeasibility(EmptyRoad(5), ConstantPlan(5, 15.0, 0));
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.worst_violation, 0.0);
  EXPECT_THAT(r.BriefReport(), HasSubstr("feasible"));
}

TEST(FeasibilityTest, C1SpeedAboveTheLimit) {
  // v0 = 20, u = (20, 20.5, 20): u(2) exceeds v̄ = 20 by 0.5; Δu = ±0.5 is within [-4.5, 2].
  const FeasibilityReport r = CheckFeasibility(EmptyRoad(3, 20.0), {{20.0, 20.5, 20.0}, {0, 0, 0}});
  ExpectViolation(r, "C1", -1, 2, 0.5);
  EXPECT_THAT(r.message, HasSubstr("C1 violated by 0.5 at step 2"));
}

TEST(FeasibilityTest, C1NegativeSpeed) {
  // v0 = 1, u = (0, -0.25): u(2) < 0 by 0.25.
  ExpectViolation(CheckFeasibility(EmptyRoad(2, 1.0), {{0.0, -0.25}, {0, 0}}), "C1", -1, 2, 0.25);
}

TEST(FeasibilityTest, C2AccelerationAndDeceleration) {
  // v0 = 10: u = (10, 13, 13) has Δu(2) = 3 > A_max Ts = 2 by 1.
  ExpectViolation(CheckFeasibility(EmptyRoad(3, 10.0), {{10.0, 13.0, 13.0}, {0, 0, 0}}), "C2", -1, 2, 1.0);
  // u = (10, 5, 5) has Δu(2) = -5 < A_min Ts = -4.5 by 0.5.
  ExpectViolation(CheckFeasibility(EmptyRoad(3, 10.0), {{10.0, 5.0, 5.0}, {0, 0, 0}}), "C2", -1, 2, 0.5);
}

TEST(FeasibilityTest, C3TooCloseBehindAnOwnLaneLeader) {
  // Ego s0 = 10, v = 20 constant: s(j) = 10 + 10 j. Leader ŝ(j) = 40 + 5 j (10 m/s),
  // clearance L + M0 + Mv v̂/v̄ = 5 + 10 + 2.5 = 17.5. Gap ŝ - s = 30 - 5 j:
  // 25, 20, 15, 10 for j = 1..4, violations 0, 0, 2.5, 7.5: the worst is 7.5 at step 4.
  Instance in = test_support::SlowLeader(4);
  in.ego = {.s = 10.0, .v = 20.0};
  const FeasibilityReport r = CheckFeasibility(in, ConstantPlan(4, 20.0, 0));
  ExpectViolation(r, "C3", 0, 4, 7.5);
  EXPECT_THAT(r.message, HasSubstr("for vehicle 0 (own.lead1)"));
  // In the oncoming lane (C3) does not bind and there is no oncoming vehicle.
  EXPECT_TRUE(CheckFeasibility(in, ConstantPlan(4, 20.0, 1)).feasible);
}

TEST(FeasibilityTest, OnlyTheAheadSideHolds) {
  // A follower at ŝ(j) = -30 + 5 j (10 m/s), ego at s(j) = 7.5 j (15 m/s): ŝ - s < 0, so the
  // "behind" side fails, but s - ŝ = 30 + 2.5 j >= 17.5 satisfies the "ahead" side.
  Instance in = EmptyRoad(4, 15.0);
  in.vehicles.push_back(ConstantSpeedVehicle("own.follow", kOwnLane, -30.0, 10.0, 4, in.dt));
  EXPECT_TRUE(CheckFeasibility(in, ConstantPlan(4, 15.0, 0)).feasible);
}

TEST(FeasibilityTest, PassingSwitchesFromBehindToAhead) {
  // Ego s(j) = 10 j (20 m/s), leader ŝ(j) = 25 + 2.5 j (5 m/s), clearance 5 + 10 + 1.25 = 16.25.
  // ŝ - s = 25 - 7.5 j: 17.5 (behind holds), 10, 2.5, -5, -12.5, -20 (ahead holds).
  Instance in = EmptyRoad(6, 20.0);
  in.vehicles.push_back(ConstantSpeedVehicle("own.lead1", kOwnLane, 25.0, 5.0, 6, in.dt));
  const std::vector<double> u(6, 20.0);
  EXPECT_TRUE(CheckFeasibility(in, {u, {0, 1, 1, 1, 1, 0}}).feasible);
  // Back too early at j = 5: |-12.5| falls 16.25 - 12.5 = 3.75 short.
  ExpectViolation(CheckFeasibility(in, {u, {0, 1, 1, 1, 0, 0}}), "C3", 0, 5, 3.75);
}

TEST(FeasibilityTest, C4EgoSpeedTermDecides) {
  // Oncoming ŝ(j) = 45 - 5 j (10 m/s), ego s(j) = 5 j (10 m/s), D = 1: gap 35, 25.
  // Data part Lq + mq = 5 + 10 + 5·10/20 + 10·10/20 = 22.5; with (Ml/v̄) u = 0.5·10 = 5 the
  // clearance is 27.5: the gap of 25 at j = 2 passes the data part but fails by 2.5 in all.
  // A far own-lane follower comes first, so the oncoming vehicle is vehicle 1.
  Instance in = EmptyRoad(2, 10.0);
  in.vehicles.push_back(ConstantSpeedVehicle("own.follow", kOwnLane, -200.0, 10.0, 2, in.dt));
  in.vehicles.push_back(ConstantSpeedVehicle("onc.1", kOncomingLane, 45.0, 10.0, 2, in.dt));
  ASSERT_DOUBLE_EQ(in.Clearance(1, 2), 22.5);
  const FeasibilityReport r = CheckFeasibility(in, ConstantPlan(2, 10.0, 1));
  ExpectViolation(r, "C4", 1, 2, 2.5);
  EXPECT_THAT(r.message, HasSubstr("(onc.1)"));
  EXPECT_TRUE(CheckFeasibility(in, ConstantPlan(2, 10.0, 0)).feasible);  // (C4) off in own lane
}

TEST(FeasibilityTest, AccelerationTermOfTheMargin) {
  // v̂ = (10, 12): (Ma/A_max) |Δv̂| / Ts = (5/4)·2/0.5 = 5 on top of 5 + 10 + 5·12/20 = 18.
  Instance in = EmptyRoad(1, 10.0);
  in.vehicles.push_back({"own.lead1", kOwnLane, 5.0, {40.0, 45.5}, {10.0, 12.0}});
  EXPECT_DOUBLE_EQ(in.DataMargin(0, 1), 10.0 + 3.0 + 5.0);
  // Clearance 5 + 18 = 23; with u = 10, s(1) = 5 and the gap ŝ - s = 40.5 >= 23.
  EXPECT_TRUE(CheckFeasibility(in, ConstantPlan(1, 10.0, 0)).feasible);
}

TEST(FeasibilityTest, TheWorstViolationIsReported) {
  // s0 = 10, v0 = 20, u = (20, 17, 20, 20): Δu(3) = 3 breaks (C2) by 1. Positions
  // s = 20, 29.25, 38.5, 48.5 against ŝ = 45, 50, 55, 60 leave gaps 25, 20.75, 16.5, 11.5,
  // so (C3) fails by 1 at j = 3 and by 6 at j = 4: the worst is C3 at step 4.
  Instance in = test_support::SlowLeader(4);
  in.ego = {.s = 10.0, .v = 20.0};
  ExpectViolation(CheckFeasibility(in, {{20.0, 17.0, 20.0, 20.0}, {0, 0, 0, 0}}), "C3", 0, 4, 6.0);
  // In the oncoming lane only the (C2) violation remains.
  ExpectViolation(CheckFeasibility(in, {{20.0, 17.0, 20.0, 20.0}, {1, 1, 1, 1}}), "C2", -1, 3, 1.0);
}

TEST(FeasibilityTest, Tolerance) {
  // u(1) = 20 + 5e-7 is within the 1e-6 tolerance, 20 + 2e-6 is not.
  EXPECT_TRUE(CheckFeasibility(EmptyRoad(1, 20.0), {{20.0 + 5e-7}, {0}}).feasible);
  EXPECT_FALSE(CheckFeasibility(EmptyRoad(1, 20.0), {{20.0 + 2e-6}, {0}}).feasible);
  EXPECT_TRUE(CheckFeasibility(EmptyRoad(1, 20.0), {{20.0 + 2e-6}, {0}}, 1e-5).feasible);
}

TEST(FeasibilityTest, MalformedPlans) {
  const Instance in = EmptyRoad(3);
  ExpectViolation(CheckFeasibility(in, ConstantPlan(2, 15.0, 0)), "shape", -1, -1, INFINITY);
  ExpectViolation(CheckFeasibility(in, {{15.0, 15.0, 15.0}, {0, 2, 0}}), "shape", -1, 2, INFINITY);
  const FeasibilityReport nan = CheckFeasibility(in, {{15.0, NAN, 15.0}, {0, 0, 0}});
  EXPECT_FALSE(nan.feasible);
  EXPECT_EQ(nan.step, 2);
}

}  // namespace
}  // namespace overtake::formulation
