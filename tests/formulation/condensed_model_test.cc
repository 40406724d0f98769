// The condensed model is the problem's continuous part: at random plans inside (C1)-(C2) its
// objective plus γ2 ΣD is Objective(), its positions are EgoPositions(), its (C2) rows and
// bounds hold, and its rows and bounds reject a plan that breaks (C1) or (C2).
#include "formulation/condensed_model.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "formulation/feasibility.h"
#include "formulation/plan.h"
#include "formulation/reachable_set.h"
#include "tests/support/random_instance.h"
#include "tests/support/random_plan.h"
#include "tests/support/scenes.h"

namespace overtake::formulation {
namespace {

TEST(CondensedModelTest, ObjectiveAndPositionsAreTheProblemsOnRandomPlans) {
  int checked = 0;
  for (std::uint64_t seed = 0; seed < 120; ++seed) {
    const Instance in = test_support::RandomInstance(
        seed, {.horizon = 1 + static_cast<int>(seed % 12), .weights = test_support::WeightChoice::kRandom});
    if (ComputeReachableSet(in).empty) continue;
    const CondensedModel model = BuildCondensedModel(in);
    ASSERT_EQ(model.qp.num_variables, in.horizon);
    ASSERT_EQ(model.qp.num_rows, in.horizon);
    const Plan plan = test_support::RandomPlan(in, seed);
    double lanes = 0.0;
    for (int d : plan.lane) lanes += in.weights.lane * d;
    const double scale = 1.0 + std::abs(Objective(in, plan));
    EXPECT_NEAR(model.qp.Objective(plan.u) + lanes, Objective(in, plan), 1e-9 * scale) << "seed " << seed;
    EXPECT_LE(model.qp.MaxViolation(plan.u), 1e-9) << "seed " << seed;
    const std::vector<double> s = EgoPositions(in, plan.u);
    for (int j = 1; j <= in.horizon; ++j) {
      EXPECT_NEAR(model.Position(j, plan.u), s[j], 1e-9 * (1.0 + std::abs(s[j]))) << "seed " << seed << " j " << j;
      std::vector<std::pair<int, double>> terms;
      model.AppendPositionTerms(j, 1.0, &terms);
      double affine = model.position_constant;
      for (auto [col, a] : terms) affine += a * plan.u[col];
      EXPECT_NEAR(affine, s[j], 1e-9 * (1.0 + std::abs(s[j])));
    }
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(CondensedModelTest, RowsAndBoundsAreC1AndC2) {
  const Instance in = test_support::EmptyRoad(6, 10.0);
  const CondensedModel model = BuildCondensedModel(in);
  std::vector<double> u(6, 10.0);
  EXPECT_EQ(model.qp.MaxViolation(u), 0.0);
  u[0] = 10.0 + in.limits.a_max * in.dt + 0.5;  // (C2) at step 1 against u(0) = v0
  EXPECT_NEAR(model.qp.MaxViolation(u), 0.5, 1e-12);
  EXPECT_FALSE(CheckFeasibility(in, {u, std::vector<int>(6, 0)}).feasible);
  u.assign(6, in.limits.v_max);
  u[0] = std::min(in.limits.v_max, 10.0 + in.limits.a_max * in.dt);
  u.back() = in.limits.v_max + 0.25;  // (C1)
  EXPECT_GE(model.qp.MaxViolation(u), 0.25 - 1e-12);
}

TEST(SparseQpTest, AddRowLeavesOutZeroCoefficients) {
  SparseQp qp;
  qp.num_variables = 3;
  EXPECT_EQ(qp.AddRow({{0, 1.0}, {1, 0.0}, {2, -2.0}}, -1.0, 4.0), 0);
  EXPECT_EQ(qp.AddRow({}, -1.0, 1.0), 1);
  EXPECT_EQ(qp.num_rows, 2);
  ASSERT_EQ(qp.rows.size(), 2u);
  EXPECT_EQ(qp.rows[1].col, 2);
  EXPECT_EQ(qp.row_lower, (std::vector<double>{-1.0, -1.0}));
  EXPECT_EQ(qp.row_upper, (std::vector<double>{4.0, 1.0}));
}

}  // namespace
}  // namespace overtake::formulation
