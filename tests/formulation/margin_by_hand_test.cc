// The safety margin mp(j) of docs/formulation.md, computed by hand, against the one function
// that the encoder, the checker, every backend and the infeasibility witness share
// (Instance::DataMargin): a bug there moves all of them together, so only numbers written
// here can see it. The paper's data throughout: M0 = 10, Mv = 5, Ma = 5, Ml = 10, v̄ = 20,
// A_max = 4, Ts = 0.5, so Mv/v̄ = 0.25, (Ma/A_max)/Ts = 2.5 per m/s of |Δv̂|, Ml/v̄ = 0.5.
#include <gtest/gtest.h>

#include <string>

#include "formulation/feasibility.h"
#include "tests/support/scenes.h"

namespace overtake::formulation {
namespace {

using test_support::ConstantPlan;
using test_support::EmptyRoad;

// One-step instance (H = 1) with one vehicle of `lane`, length 5, at ŝ = (s0, s1), v̂ = (v0, v1).
Instance OneVehicle(int lane, double s0, double s1, double v0, double v1, double ego_speed) {
  Instance in = EmptyRoad(1, ego_speed);
  in.vehicles.push_back({"veh", lane, 5.0, {s0, s1}, {v0, v1}});
  return in;
}

TEST(MarginByHand, DeceleratingOwnLaneVehicle) {
  // v̂ = (12, 10): m = 10 + 0.25·10 + 2.5·|10 - 12| = 10 + 2.5 + 5 = 17.5 (without the
  // absolute value the braking term would subtract: 7.5). Clearance L + m = 22.5.
  const Instance in = OneVehicle(kOwnLane, 40.0, 45.5, 12.0, 10.0, 10.0);
  EXPECT_DOUBLE_EQ(in.DataMargin(0, 1), 17.5);
  EXPECT_DOUBLE_EQ(in.Clearance(0, 1), 22.5);
}

TEST(MarginByHand, AcceleratingOwnLaneVehicle) {
  // v̂ = (8, 9): m = 10 + 0.25·9 + 2.5·1 = 14.75, clearance 19.75.
  const Instance in = OneVehicle(kOwnLane, 40.0, 44.25, 8.0, 9.0, 10.0);
  EXPECT_DOUBLE_EQ(in.DataMargin(0, 1), 14.75);
  EXPECT_DOUBLE_EQ(in.Clearance(0, 1), 19.75);
}

TEST(MarginByHand, OncomingVehicleBrakingAndAccelerating) {
  // Braking v̂ = (16, 14): m = 10 + 0.25·14 + 2.5·2 + 0.5·14 = 10 + 3.5 + 5 + 7 = 25.5.
  const Instance braking = OneVehicle(kOncomingLane, 100.0, 92.5, 16.0, 14.0, 10.0);
  EXPECT_DOUBLE_EQ(braking.DataMargin(0, 1), 25.5);
  EXPECT_DOUBLE_EQ(braking.Clearance(0, 1), 30.5);
  // Accelerating v̂ = (12, 14): the same 25.5; the Δv̂ term has no sign.
  const Instance accelerating = OneVehicle(kOncomingLane, 100.0, 93.5, 12.0, 14.0, 10.0);
  EXPECT_DOUBLE_EQ(accelerating.DataMargin(0, 1), 25.5);
  // (C4)'s ego term: (Ml/v̄) u(j) = 0.5 u(j).
  EXPECT_DOUBLE_EQ(braking.EgoSpeedFactor(), 0.5);
}

TEST(MarginByHand, LaterStepsUseTheirOwnSpeedChange) {
  // v̂ = (10, 10, 6, 6): steps 1..3 give |Δv̂| = 0, 4, 0, so m = 12.5, 10 + 1.5 + 10 = 21.5, 11.5.
  Instance in = EmptyRoad(3, 10.0);
  in.vehicles.push_back({"veh", kOwnLane, 5.0, {40.0, 45.0, 49.0, 52.0}, {10.0, 10.0, 6.0, 6.0}});
  EXPECT_DOUBLE_EQ(in.DataMargin(0, 1), 12.5);
  EXPECT_DOUBLE_EQ(in.DataMargin(0, 2), 21.5);
  EXPECT_DOUBLE_EQ(in.DataMargin(0, 3), 11.5);
}

// The checker draws the line where the hand-computed clearance says, on both sides of it.
// Ego: v0 = u(1) = 10, so s(1) = 0.5·(10 + 10)/2 = 5.
TEST(MarginByHand, CheckerDrawsTheLineAtTheHandComputedClearance) {
  struct Case {
    std::string what;
    int lane;
    double v0, v1;
    double clearance;  // by hand: Lp + mp(1) [+ 0.5 u(1) = 5 for oncoming]
  };
  const Case cases[] = {
      {"own lane, braking 12 -> 10", kOwnLane, 12.0, 10.0, 5.0 + 17.5},
      {"own lane, accelerating 8 -> 9", kOwnLane, 8.0, 9.0, 5.0 + 14.75},
      {"oncoming, braking 16 -> 14", kOncomingLane, 16.0, 14.0, 5.0 + 25.5 + 5.0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const int lane = c.lane;  // the ego meets the vehicle in its lane
    for (const double side : {+1.0, -1.0}) {
      // ŝ(1) = s(1) ± (clearance ∓ 0.01): 1 cm inside the forbidden interval; ± (clearance + 0.01): outside.
      const double inside = 5.0 + side * (c.clearance - 0.01), outside = 5.0 + side * (c.clearance + 0.01);
      EXPECT_FALSE(CheckFeasibility(OneVehicle(lane, inside, inside, c.v0, c.v1, 10.0), ConstantPlan(1, 10.0, lane)).feasible);
      EXPECT_TRUE(CheckFeasibility(OneVehicle(lane, outside, outside, c.v0, c.v1, 10.0), ConstantPlan(1, 10.0, lane)).feasible);
    }
  }
}

}  // namespace
}  // namespace overtake::formulation
