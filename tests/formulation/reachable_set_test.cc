// Reachable-set bounds under (C1)-(C2), by hand and against random feasible speeds.
#include "formulation/reachable_set.h"

#include <gtest/gtest.h>

#include "formulation/feasibility.h"
#include "tests/support/random_instance.h"
#include "tests/support/random_plan.h"
#include "tests/support/scenes.h"

namespace overtake::formulation {
namespace {

using test_support::EmptyRoad;

void ExpectValues(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t j = 0; j < expected.size(); ++j) EXPECT_DOUBLE_EQ(actual[j], expected[j]) << "j=" << j;
}

TEST(ReachableSetTest, HandComputedFromTen) {
  // v0 = 10, Ts = 0.5: +2 per step up, -4.5 per step down, clamped to [0, 20].
  const ReachableSet set = ComputeReachableSet(EmptyRoad(4, 10.0));
  EXPECT_FALSE(set.empty);
  ExpectValues(set.v_max, {10, 12, 14, 16, 18});
  ExpectValues(set.v_min, {10, 5.5, 1, 0, 0});
  // s_max: 0.25 (10+12) = 5.5, + 0.25 (12+14) = 12, + 0.25 (14+16) = 19.5, + 0.25 (16+18) = 28.
  ExpectValues(set.s_max, {0, 5.5, 12, 19.5, 28});
  // s_min: 0.25 (10+5.5) = 3.875, + 0.25 (5.5+1) = 5.5, + 0.25 (1+0) = 5.75, + 0 = 5.75.
  ExpectValues(set.s_min, {0, 3.875, 5.5, 5.75, 5.75});
}

TEST(ReachableSetTest, CappedAtTheSpeedLimit) {
  const ReachableSet set = ComputeReachableSet(EmptyRoad(3, 19.0));
  ExpectValues(set.v_max, {19, 20, 20, 20});
  ExpectValues(set.v_min, {19, 14.5, 10, 5.5});
}

TEST(ReachableSetTest, StartAboveTheLimit) {
  // v0 = 22 > v̄: u(1) <= 20 and u(1) >= 22 - 4.5 = 17.5.
  const ReachableSet set = ComputeReachableSet(EmptyRoad(2, 22.0));
  EXPECT_FALSE(set.empty);
  ExpectValues(set.v_max, {22, 20, 20});
  ExpectValues(set.v_min, {22, 17.5, 13});
  ExpectValues(set.s_max, {0, 10.5, 20.5});  // 0.25 (22+20), + 0.25 (20+20)
  // v0 = 24.5: 24.5 - 4.5 = 20 = v̄, a single speed is left at step 1.
  const ReachableSet edge = ComputeReachableSet(EmptyRoad(2, 24.5));
  EXPECT_FALSE(edge.empty);
  EXPECT_DOUBLE_EQ(edge.v_min[1], 20.0);
  EXPECT_DOUBLE_EQ(edge.v_max[1], 20.0);
}

TEST(ReachableSetTest, EmptyWhenEvenFullBrakingStaysAboveTheLimit) {
  EXPECT_TRUE(ComputeReachableSet(EmptyRoad(2, 24.6)).empty);  // 24.6 - 4.5 > 20
  EXPECT_TRUE(ComputeReachableSet(EmptyRoad(2, 30.0)).empty);
}

TEST(ReachableSetTest, RandomFeasibleSpeedsStayInsideAndExtremesAreFeasible) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Instance in = test_support::RandomInstance(seed, {.horizon = 1 + static_cast<int>(seed % 20)});
    in.ego.v = (seed % 7 == 0) ? 20.0 + static_cast<double>(seed % 5) : in.ego.v;  // sometimes above v̄
    const ReachableSet set = ComputeReachableSet(in);
    ASSERT_FALSE(set.empty);
    in.vehicles.clear();  // judge (C1)-(C2) alone
    for (const auto& profile : {set.v_max, set.v_min}) {
      const Plan extreme{{profile.begin() + 1, profile.end()}, std::vector<int>(in.horizon, 0)};
      EXPECT_TRUE(CheckFeasibility(in, extreme).feasible) << "seed " << seed;
    }
    for (std::uint64_t k = 0; k < 10; ++k) {
      const Plan plan = test_support::RandomPlan(in, seed * 100 + k);
      ASSERT_TRUE(CheckFeasibility(in, plan).feasible);
      const std::vector<double> s = EgoPositions(in, plan.u);
      for (int j = 1; j <= in.horizon; ++j) {
        EXPECT_LE(plan.u[j - 1], set.v_max[j] + 1e-12);
        EXPECT_GE(plan.u[j - 1], set.v_min[j] - 1e-12);
        EXPECT_LE(s[j], set.s_max[j] + 1e-9);
        EXPECT_GE(s[j], set.s_min[j] - 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace overtake::formulation
