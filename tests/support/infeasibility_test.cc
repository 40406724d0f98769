#include "tests/support/infeasibility.h"

#include <gtest/gtest.h>

#include "tests/support/scenes.h"

namespace overtake::test_support {
namespace {

TEST(InfeasibilityWitnessTest, SqueezedMidOvertakeFailsAtStepOne) {
  EXPECT_EQ(InfeasibilityWitness(SqueezedMidOvertake()), 1);
}

TEST(InfeasibilityWitnessTest, FreeRoadHasNoWitness) {
  EXPECT_EQ(InfeasibilityWitness(EmptyRoad()), -1);
  EXPECT_EQ(InfeasibilityWitness(LeaderAndOncoming()), -1);
}

TEST(InfeasibilityWitnessTest, OverspeedEmptiesTheReachableSet) {
  // v0 + A_min Ts = 25 - 4.5 = 20.5 > v̄ = 20.
  EXPECT_EQ(InfeasibilityWitness(EmptyRoad(20, 25.0)), 0);
  EXPECT_EQ(InfeasibilityWitness(EmptyRoad(20, 24.5)), -1);
}

TEST(InfeasibilityWitnessTest, OpenIntervalsThatOnlyTouchLeaveAGap) {
  // Two own-lane vehicles whose forbidden intervals meet at one point leave that point free,
  // so own lane is not covered however the oncoming lane looks. H = 1, ego s(1) in
  // [0.5 (10 + 5.5)/2, 0.5 (10 + 12)/2] = [3.875, 5.5]. Clearances 5 + 10 + 5·10/20 = 17.5:
  // vehicles at ŝ(1) = 4.5 - 17.5 = -13 and 4.5 + 17.5 = 22 touch at 4.5.
  Instance in = EmptyRoad(1, 10.0);
  in.vehicles.push_back(ConstantSpeedVehicle("own.follow", 0, -13.0 - 5.0, 10.0, 1, in.dt));
  in.vehicles.push_back(ConstantSpeedVehicle("own.lead1", 0, 22.0 - 5.0, 10.0, 1, in.dt));
  in.vehicles.push_back(ConstantSpeedVehicle("onc.1", 1, 10.0, 10.0, 1, in.dt));  // covers all of it
  EXPECT_EQ(InfeasibilityWitness(in, 0.0), -1);
  in.vehicles[1].s = {16.0, 21.0};  // now the intervals overlap by 1 m
  EXPECT_EQ(InfeasibilityWitness(in, 0.0), 1);
}

}  // namespace
}  // namespace overtake::test_support
