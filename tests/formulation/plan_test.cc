// Ego positions and the objective on hand-computed cases.
#include "formulation/plan.h"

#include <gtest/gtest.h>

#include "tests/support/scenes.h"

namespace overtake::formulation {
namespace {

TEST(EgoPositionsTest, TrapezoidRule) {
  Instance in = test_support::EmptyRoad(3, 10.0);
  in.ego.s = 100.0;
  // s(1) = 100 + 0.5 (10 + 12)/2 = 105.5, s(2) = 105.5 + 0.5 (12 + 14)/2 = 112,
  // s(3) = 112 + 0.5 (14 + 14)/2 = 119.
  const std::vector<double> s = EgoPositions(in, {12.0, 14.0, 14.0});
  ASSERT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(s[0], 100.0);
  EXPECT_DOUBLE_EQ(s[1], 105.5);
  EXPECT_DOUBLE_EQ(s[2], 112.0);
  EXPECT_DOUBLE_EQ(s[3], 119.0);
}

TEST(ObjectiveTest, PaperWeights) {
  const Instance in = test_support::EmptyRoad(3, 10.0);  // γ = 1, 2, 0.5; u(0) = 10
  // -γ1 Σu = -(12 + 14 + 14) = -40; γ2 ΣD = 2·2 = 4; γ3 Σ(Δu)² = 0.5 (2² + 2² + 0²) = 4.
  EXPECT_DOUBLE_EQ(Objective(in, {{12.0, 14.0, 14.0}, {0, 1, 1}}), -32.0);
}

TEST(ObjectiveTest, EachWeightAlone) {
  Instance in = test_support::EmptyRoad(2, 10.0);
  const Plan plan{{13.0, 11.0}, {1, 0}};
  in.weights = {1.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(Objective(in, plan), -24.0);  // -(13 + 11)
  in.weights = {0.0, 3.0, 0.0};
  EXPECT_DOUBLE_EQ(Objective(in, plan), 3.0);  // 3·(1 + 0)
  in.weights = {0.0, 0.0, 2.0};
  EXPECT_DOUBLE_EQ(Objective(in, plan), 26.0);  // 2 ((13 - 10)² + (11 - 13)²) = 2·13
}

TEST(ObjectiveTest, StartingInTheOncomingLaneCostsNothingByItself) {
  Instance in = test_support::EmptyRoad(2, 10.0);
  in.ego.lane = kOncomingLane;  // D(0) is data, not a term of the sum
  EXPECT_DOUBLE_EQ(Objective(in, test_support::ConstantPlan(2, 10.0, 0)), -20.0);
}

}  // namespace
}  // namespace overtake::formulation
