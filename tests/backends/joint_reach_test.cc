// The joint (s, u) presolve of bnb (solvers/bnb/joint_reach.h): hand-computed sets on a two-step
// instance, and the validity property on the data sets: every feasible plan that `enum` finds
// (an independent search) lies, at every step, inside one of the presolved options, within its
// range and its bounds on s ∓ f u; and bnb's root bound never exceeds the optimum.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "formulation/plan.h"
#include "formulation/reachable_set.h"
#include "solvers/bnb/joint_reach.h"
#include "solvers/bnb/step_options.h"
#include "tests/backends/backend_test_support.h"

namespace overtake {
namespace {

using solvers::bnb::StepOption;
using solvers::bnb::StepOptions;
constexpr double kInf = std::numeric_limits<double>::infinity();

// s0 = 0, v0 = 10, Ts = 0.5, A_max = 4, A_min = -9, v̄ = 20, f = 0.5 (set on the options).
// Step 1: x(1) = (5 + w/4, 10 + w), w in [-4.5, 2]. One oncoming option with s + f u <= 11:
// 10 + 3w/4 <= 11, so w <= 4/3: s(1) in [3.875, 16/3] (the position-only range ends at
// min(11 - f v_min(1), s_max(1)) = 5.5), s + f u in [6.625, 11], s - f u = -w/4 >= -1/3.
// Step 2: s(2) = s(1) + Ts u(1) + w'/4 <= 16/3 + 17/3 + 1/2 = 11.5 (u(1) <= 34/3, w' <= 2),
// while the reachable set alone allows s_max(2) = 12: an own-lane option s(2) >= 11.75 is
// reachable by positions and speeds separately but not together, and is dropped.
TEST(JointReach, TwoStepsByHand) {
  formulation::Instance instance;
  instance.horizon = 2;
  instance.dt = 0.5;
  instance.limits.v_max = 20.0;
  instance.limits.a_max = 4.0;
  instance.limits.a_min = -9.0;
  instance.ego.s = 0.0;
  instance.ego.v = 10.0;
  const formulation::ReachableSet reach = formulation::ComputeReachableSet(instance);
  ASSERT_NEAR(reach.s_max[1], 5.5, 1e-12);
  ASSERT_NEAR(reach.s_max[2], 12.0, 1e-12);

  StepOptions options;
  options.ego_speed_factor = 0.5;
  options.options.resize(3);
  options.minus_low.assign(3, -kInf);
  options.plus_high.assign(3, kInf);
  StepOption oncoming{1, -kInf, kInf, -kInf, 11.0};
  oncoming.range_low = reach.s_min[1];
  oncoming.range_high = std::min(11.0 - 0.5 * reach.v_min[1], reach.s_max[1]);
  options.options[1] = {oncoming};
  StepOption behind{0, -kInf, 11.0};
  behind.range_low = reach.s_min[2], behind.range_high = 11.0;
  StepOption ahead{0, 11.75, kInf};
  ahead.range_low = 11.75, ahead.range_high = reach.s_max[2];
  options.options[2] = {behind, ahead};

  const solvers::bnb::JointReachReport report = solvers::bnb::TightenByJointReach(instance, &options);
  EXPECT_EQ(report.options_dropped, 1);
  ASSERT_EQ(options.options[1].size(), 1u);
  const StepOption& one = options.options[1][0];
  EXPECT_NEAR(one.range_low, 3.875, 1e-6);
  EXPECT_NEAR(one.range_high, 16.0 / 3.0, 1e-6);
  EXPECT_NEAR(one.plus_high, 11.0, 1e-6);
  EXPECT_NEAR(one.minus_low, -1.0 / 3.0, 1e-6);
  EXPECT_NEAR(options.plus_high[1], 11.0, 1e-6);
  ASSERT_EQ(options.options[2].size(), 1u);
  EXPECT_EQ(options.options[2][0].lane, 0);
  EXPECT_NEAR(options.options[2][0].range_high, 11.0, 1e-6);  // 11.5 reachable, the gap ends at 11
}

// Step j of a feasible plan at (s, u), lane d: inside some presolved option of step j. A plan
// in the oncoming lane where the own lane is free is first moved to the own lane (the dominance
// rule of step_options.h: the same speeds stay feasible).
bool InsideSomeOption(const StepOptions& options, int j, double s, double u, int lane) {
  constexpr double kTol = 1e-6;
  const double f = options.ego_speed_factor;
  for (int pass = 0; pass < 2; ++pass) {
    const int d = pass == 0 ? lane : 0;
    for (const StepOption& o : options.options[j]) {
      if (o.lane != d) continue;
      if (s < o.range_low - kTol || s > o.range_high + kTol || s < o.s_low - kTol || s > o.s_high + kTol) continue;
      if (s - f * u < o.minus_low - kTol || s + f * u > o.plus_high + kTol) continue;
      if (d == 1 && (s - f * u < o.low - kTol || s + f * u > o.high + kTol)) continue;
      if (s - f * u < options.minus_low[j] - kTol || s + f * u > options.plus_high[j] + kTol) return false;
      return true;
    }
  }
  return false;
}

void ExpectPlansInsideOptions(const std::string& dir, int stride) {
  const std::vector<formulation::Instance> instances = testing::ReadInstanceDirectory(dir);
  const auto reference = testing::ReferenceEnumeration(2);
  int plans = 0;
  for (std::size_t n = 0; n < instances.size(); n += stride) {
    const formulation::Instance& instance = instances[n];
    const solvers::Solution heuristic = reference->Solve(instance);
    if (!solvers::HasPlan(heuristic.status)) continue;
    ++plans;
    const formulation::ReachableSet reach = formulation::ComputeReachableSet(instance);
    StepOptions options = solvers::bnb::ComputeStepOptions(instance, reach);
    solvers::bnb::TightenByJointReach(instance, &options);
    const std::vector<double> s = formulation::EgoPositions(instance, heuristic.plan.u);
    for (int j = 1; j <= instance.horizon; ++j)
      EXPECT_TRUE(InsideSomeOption(options, j, s[j], heuristic.plan.u[j - 1], heuristic.plan.lane[j - 1]))
          << dir << " #" << n << " step " << j << ": s = " << s[j] << ", u = " << heuristic.plan.u[j - 1];
  }
  EXPECT_GT(plans, 0) << dir;
}

TEST(JointReach, EveryFeasiblePlanStaysInsideThePresolvedOptions) {
  ExpectPlansInsideOptions("data/dense/hard", 1);
  ExpectPlansInsideOptions("data/dense/random", 1);
  ExpectPlansInsideOptions("data/sim-instances/h20", 3);
  ExpectPlansInsideOptions("data/instances", 2);
}

// The root bound (stats.root_bound) is a lower bound: never above the optimum of full enumeration
// (H = 10, 12) nor above bnb's own optimum on the hard set.
TEST(JointReach, RootBoundNeverExceedsTheOptimum) {
  const auto bnb = solvers::Create("bnb", {{"time_limit_ms", "1e9"}});
  for (const char* file : {
           "data/sim-instances/h10/single-t0001920_cav.ba.5.json",
           "data/sim-instances/h12/cooperative-10-t0001905_cav.ba.10.json",
           "data/sim-instances/h12/global-10-t0001920_cav.ab.10.json",
       }) {
    SCOPED_TRACE(file);
    const formulation::Instance instance = formulation::ReadInstanceFile(file);
    const solvers::Solution reference = testing::ReferenceSolve(instance);
    const solvers::Solution got = bnb->Solve(instance);
    ASSERT_EQ(got.status, reference.status);
    if (reference.status != solvers::Status::kOptimal) continue;
    ASSERT_TRUE(got.stats.root_bound.has_value());
    EXPECT_LE(*got.stats.root_bound, reference.objective + 1e-6);
  }
  for (const formulation::Instance& instance : testing::ReadInstanceDirectory("data/dense/random")) {
    const solvers::Solution got = bnb->Solve(instance);
    if (got.status != solvers::Status::kOptimal) continue;
    ASSERT_TRUE(got.stats.root_bound.has_value());
    EXPECT_LE(*got.stats.root_bound, got.objective + 1e-6);
  }
}

}  // namespace
}  // namespace overtake

namespace overtake {
namespace {

// The lane-term bound's multipliers live on the undecided steps only (docs/decisions/core.md): a
// λ left on a decided oncoming step charged it twice and cut this scene's optimum (bnb -112.6758,
// enum with 3 switches -112.7067).
TEST(JointReach, LaneTermBoundKeepsTheOptimumOfAHardScene) {
  const formulation::Instance instance =
      formulation::ReadInstanceFile("data/dense/hard/global-12-t0001130_cav.ab.7_committed.json");
  const solvers::Solution got = solvers::Create("bnb", {{"time_limit_ms", "1e9"}})->Solve(instance);
  const solvers::Solution heuristic = testing::ReferenceEnumeration(3)->Solve(instance);
  ASSERT_EQ(got.status, solvers::Status::kOptimal) << got.BriefReport();
  ASSERT_TRUE(solvers::HasPlan(heuristic.status)) << heuristic.BriefReport();
  EXPECT_LE(got.objective, heuristic.objective + testing::AgreementTolerance(heuristic.objective));
  EXPECT_NEAR(got.objective, -112.7067198390, 1e-6);
}

}  // namespace
}  // namespace overtake
