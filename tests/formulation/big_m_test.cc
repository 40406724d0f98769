// The big-M encoding is the problem: at integral points, (u, D) satisfies (C1)-(C4) iff some
// side binaries z satisfy every row, each big-M row is relaxed exactly when it should be,
// and the encoding's objective is Objective().
#include "formulation/big_m.h"

#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "formulation/feasibility.h"
#include "tests/support/random_instance.h"
#include "tests/support/random_plan.h"
#include "tests/support/scenes.h"

namespace overtake::formulation {
namespace {

constexpr double kTol = kFeasibilityTolerance;

// Row activities A x.
std::vector<double> Activities(const SparseQp& qp, const std::vector<double>& x) {
  std::vector<double> ax(qp.num_rows, 0.0);
  for (const SparseEntry& e : qp.rows) ax[e.row] += e.value * x[e.col];
  return ax;
}

struct Point {
  const Instance& in;
  const BigMEncoding& enc;
  std::map<std::string, int> row_of;  // row name -> index

  Point(const Instance& instance, const BigMEncoding& encoding) : in(instance), enc(encoding) {
    for (int r = 0; r < enc.qp.num_rows; ++r) row_of[enc.row_names[r]] = r;
  }

  std::vector<double> X(const Plan& plan, const std::vector<int>& z) const {
    std::vector<double> x(enc.qp.num_variables, 0.0);
    for (int j = 1; j <= in.horizon; ++j) {
      x[enc.UIndex(j)] = plan.u[j - 1];
      x[enc.LaneIndex(j)] = plan.lane[j - 1];
    }
    for (std::size_t k = 0; k < z.size(); ++k) x[enc.SideIndex(static_cast<int>(k))] = z[k];
    return x;
  }

  // z from the actual relative position: 1 (ahead) when s(j) >= ŝp(j).
  std::vector<int> ActualSides(const Plan& plan) const {
    const std::vector<double> s = EgoPositions(in, plan.u);
    std::vector<int> z;
    for (const SideVariable& side : enc.sides) z.push_back(s[side.step] >= in.vehicles[side.vehicle].s[side.step]);
    return z;
  }

  // Slack of a named row at x (>= 0 when it holds; every big-M row is "activity >= lower").
  double Slack(const std::string& name, const std::vector<double>& ax) const {
    const int r = row_of.at(name);
    return std::min(ax[r] - enc.qp.row_lower[r], enc.qp.row_upper[r] - ax[r]);
  }
};

std::string Name(const char* side, const Vehicle& veh, int p, int j) {
  return std::string(veh.lane == kOwnLane ? "C3." : "C4.") + side + "[p=" + std::to_string(p) +
         ",j=" + std::to_string(j) + "]";
}

// Instances for the property tests: every scene kind, H <= 10, random weights.
std::vector<Instance> TestInstances() {
  using test_support::SceneKind;
  std::vector<Instance> out;
  for (std::uint64_t seed = 0; seed < 160; ++seed) {
    const SceneKind kind = static_cast<SceneKind>(seed % 4);
    Instance in = test_support::RandomInstance(
        seed, {.horizon = 2 + static_cast<int>(seed % 9), .kind = kind, .weights = test_support::WeightChoice::kRandom});
    if (!ComputeReachableSet(in).empty) out.push_back(std::move(in));
  }
  return out;
}

TEST(BigMTest, LayoutOfVariablesAndRows) {
  const Instance in = test_support::LeaderAndOncoming(4);
  const BigMEncoding enc = EncodeBigM(in, ComputeReachableSet(in));
  ASSERT_EQ(enc.sides.size(), 8u);  // 2 vehicles x 4 steps
  EXPECT_EQ(enc.qp.num_variables, 4 + 4 + 8);
  EXPECT_EQ(enc.qp.num_rows, 4 + 2 * 8);  // (C2) per step, two big-M rows per side
  EXPECT_EQ(enc.row_names.size(), static_cast<std::size_t>(enc.qp.num_rows));
  for (int j = 1; j <= 4; ++j) {
    EXPECT_FALSE(enc.integer[enc.UIndex(j)]);
    EXPECT_EQ(enc.qp.upper[enc.UIndex(j)], 20.0);  // (C1)
    EXPECT_TRUE(enc.integer[enc.LaneIndex(j)]);
  }
  for (std::size_t k = 0; k < enc.sides.size(); ++k) EXPECT_TRUE(enc.integer[enc.SideIndex(static_cast<int>(k))]);
}

TEST(BigMTest, FeasibleIffSomeSidesSatisfyAllRows) {
  int feasible = 0, infeasible = 0;
  for (const Instance& in : TestInstances()) {
    const BigMEncoding enc = EncodeBigM(in, ComputeReachableSet(in));
    const Point point(in, enc);
    for (std::uint64_t k = 0; k < 25; ++k) {
      const Plan plan = test_support::RandomPlan(in, k);
      const bool ok = CheckFeasibility(in, plan).feasible;
      (ok ? feasible : infeasible)++;
      const double violation = enc.qp.MaxViolation(point.X(plan, point.ActualSides(plan)));
      EXPECT_EQ(ok, violation <= kTol) << "violation " << violation << "\n" << CheckFeasibility(in, plan).BriefReport();
    }
  }
  // Both outcomes occur often enough for the equivalence to mean something.
  EXPECT_GT(feasible, 300);
  EXPECT_GT(infeasible, 300);
}

TEST(BigMTest, EachRowIsRelaxedExactlyWhenItShouldBe) {
  // With c = Lp + mp(j) (+ (Ml/v̄) u(j) for oncoming p) and g = 1 when the constraint is off
  // (D(j) = 1 for own-lane p, D(j) = 0 for oncoming p):
  //   behind row holds  <=>  g = 1  or  z = 1  or  ŝ - s >= c
  //   ahead  row holds  <=>  g = 1  or  z = 0  or  s - ŝ >= c
  int checked = 0;
  for (const Instance& in : TestInstances()) {
    const BigMEncoding enc = EncodeBigM(in, ComputeReachableSet(in));
    const Point point(in, enc);
    for (std::uint64_t k = 0; k < 8; ++k) {
      const Plan plan = test_support::RandomPlan(in, 1000 + k);
      const std::vector<double> s = EgoPositions(in, plan.u);
      for (int z = 0; z <= 1; ++z) {
        const std::vector<double> ax = Activities(enc.qp, point.X(plan, std::vector<int>(enc.sides.size(), z)));
        for (const auto [p, j] : enc.sides) {
          const Vehicle& veh = in.vehicles[p];
          const bool off = plan.lane[j - 1] != veh.lane;
          double c = in.Clearance(p, j);
          if (veh.lane == kOncomingLane) c += in.EgoSpeedFactor() * plan.u[j - 1];
          const double behind = veh.s[j] - s[j] - c, ahead = s[j] - veh.s[j] - c;
          if (std::abs(behind) < 1e-6 || std::abs(ahead) < 1e-6) continue;  // too close to call
          EXPECT_EQ(point.Slack(Name("behind", veh, p, j), ax) >= -kTol, off || z == 1 || behind >= 0);
          EXPECT_EQ(point.Slack(Name("ahead", veh, p, j), ax) >= -kTol, off || z == 0 || ahead >= 0);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(BigMTest, C1AndC2RowsAndBounds) {
  const Instance in = test_support::EmptyRoad(3, 10.0);
  const BigMEncoding enc = EncodeBigM(in, ComputeReachableSet(in));
  const Point point(in, enc);
  // Δu(2) = 3 > 2 breaks (C2) by 1; u(3) = 20.5 breaks (C1) by 0.5; a side-free instance.
  EXPECT_NEAR(enc.qp.MaxViolation(point.X({{10, 13, 13}, {0, 0, 0}}, {})), 1.0, 1e-12);
  EXPECT_NEAR(enc.qp.MaxViolation(point.X({{12, 14, 15}, {0, 0, 0}}, {})), 0.0, 1e-12);
  EXPECT_NEAR(enc.qp.MaxViolation(point.X({{6, 1.5, -1}, {0, 0, 0}}, {})), 1.0, 1e-12);  // u(3) < 0
  // (C2) at j = 1 uses u(0) = v0 = 10: u(1) = 5 is 0.5 below 10 - 4.5.
  EXPECT_NEAR(enc.qp.MaxViolation(point.X({{5, 5, 5}, {0, 0, 0}}, {})), 0.5, 1e-12);
}

TEST(BigMTest, ObjectiveEqualsTheProblemsAtIntegralPoints) {
  for (const Instance& in : TestInstances()) {
    const BigMEncoding enc = EncodeBigM(in, ComputeReachableSet(in));
    const Point point(in, enc);
    for (std::uint64_t k = 0; k < 5; ++k) {
      const Plan plan = test_support::RandomPlan(in, 500 + k);
      const double expected = Objective(in, plan);
      EXPECT_NEAR(enc.qp.Objective(point.X(plan, point.ActualSides(plan))), expected,
                  1e-9 * (1.0 + std::abs(expected)));
    }
  }
}

TEST(BigMTest, HandComputedObjective) {
  // v0 = 10, u = (12, 14, 14), D = (0, 1, 1): -40 + 4 + 0.5 (4 + 4 + 0) = -32 (as in plan_test).
  const Instance in = test_support::EmptyRoad(3, 10.0);
  const BigMEncoding enc = EncodeBigM(in, ComputeReachableSet(in));
  EXPECT_DOUBLE_EQ(enc.qp.Objective(Point(in, enc).X({{12, 14, 14}, {0, 1, 1}}, {})), -32.0);
}

}  // namespace
}  // namespace overtake::formulation
