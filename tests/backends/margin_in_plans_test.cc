// Plans of the exact backends against margins computed by hand from docs/formulation.md's
// definition (tests/formulation/margin_by_hand_test.cc has the arithmetic of each term): the
// backends, the checker and the encoder share Instance::DataMargin, so this is the check of
// the margin that reaches the plans.
#include <gtest/gtest.h>

#include <vector>

#include "formulation/plan.h"
#include "solvers/registry.h"
#include "tests/support/scenes.h"

namespace overtake {
namespace {

using formulation::Instance;
using formulation::kOwnLane;
using test_support::EmptyRoad;

// An exact backend following a braking leader keeps the hand-computed gap at every step.
// Leader 25 m ahead, v̂ = 10, 10, 8, 6, 6 (braking 4 m/s² for two steps); m by hand:
//   j = 1: 10 + 0.25·10 + 0      = 12.5
//   j = 2: 10 + 0.25·8  + 2.5·2  = 17.0
//   j = 3: 10 + 0.25·6  + 2.5·2  = 16.5
//   j = 4: 10 + 0.25·6  + 0      = 11.5
// A lane weight of 1000 keeps the ego in its lane, so it must stay behind by L + m. At full
// acceleration (2 m/s per step) s(3) would be 19.5, but ŝ(3) - 21.5 = 16.5: the margin binds.
TEST(MarginByHand, ExactBackendsKeepTheHandComputedGapBehindABrakingLeader) {
  Instance in = EmptyRoad(4, 10.0);
  in.weights.lane = 1000.0;
  in.vehicles.push_back({"lead", kOwnLane, 5.0, {25.0, 30.0, 34.5, 38.0, 41.0}, {10.0, 10.0, 8.0, 6.0, 6.0}});
  const double hand_clearance[] = {5.0 + 12.5, 5.0 + 17.0, 5.0 + 16.5, 5.0 + 11.5};
  for (const char* backend : {"bnb", "enum"}) {
    SCOPED_TRACE(backend);
    const solvers::Solution s = solvers::Create(backend)->Solve(in);
    ASSERT_TRUE(solvers::HasPlan(s.status)) << s.BriefReport();
    const std::vector<double> pos = formulation::EgoPositions(in, s.plan.u);
    bool some_gap_binds = false;
    for (int j = 1; j <= 4; ++j) {
      ASSERT_EQ(s.plan.lane[j - 1], kOwnLane);
      const double gap = in.vehicles[0].s[j] - pos[j];
      EXPECT_GE(gap, hand_clearance[j - 1] - 1e-6) << "step " << j;
      some_gap_binds = some_gap_binds || gap < hand_clearance[j - 1] + 1e-3;
    }
    EXPECT_TRUE(some_gap_binds) << "the scene should make the ego close up to the margin";
  }
}

}  // namespace
}  // namespace overtake
