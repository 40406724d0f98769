// Objectives with tiny weights (fuzz/known/flat_lp.json: γ1 = 8e-13, γ2 = γ3 = 0): the exact
// backends prove the optimum, as on the same instance with its weights scaled up, and report
// the objective and the bound in the instance's own units.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "formulation/instance_io.h"
#include "formulation/plan.h"
#include "solvers/registry.h"
#include "tests/support/random_instance.h"

namespace overtake {
namespace {

using solvers::Status;

TEST(TinyWeights, TheFlatLpIsSolvedToOptimalityByBnbAndEnum) {
  const formulation::Instance flat = formulation::ReadInstanceFile("fuzz/known/flat_lp.json");
  ASSERT_LT(flat.weights.speed, 1e-9);
  // enum over every lane sequence (max_switches = H: exact).
  const std::vector<std::pair<const char*, solvers::SettingValues>> backends = {
      {"bnb", {{"time_limit_ms", "10000"}}},
      {"enum", {{"time_limit_ms", "10000"}, {"max_switches", std::to_string(flat.horizon)}}}};
  for (const auto& [name, settings] : backends) {
    const solvers::Solution s = solvers::Create(name, settings)->Solve(flat);
    ASSERT_EQ(s.status, Status::kOptimal) << name << ": " << s.BriefReport();
    // No vehicle, nothing to lose by speed: u at v̄ as fast as A_max allows.
    const double u1 = std::min(flat.limits.v_max, flat.ego.v + flat.limits.a_max * flat.dt);
    EXPECT_NEAR(s.plan.u.front(), u1, 1e-6) << name;
    ASSERT_TRUE(s.bound.has_value()) << name;
    EXPECT_NEAR(*s.bound, s.objective, 1e-18 + 1e-6 * std::abs(s.objective)) << name;
  }
}

TEST(TinyWeights, ScalingEveryWeightDownScalesTheOptimumAndKeepsThePlan) {
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    const formulation::Instance in = test_support::RandomInstance(seed);
    formulation::Instance tiny = in;
    const double f = 1e-9;
    tiny.weights.speed *= f, tiny.weights.lane *= f, tiny.weights.smooth *= f;
    const solvers::Solution a = solvers::Create("bnb")->Solve(in);
    const solvers::Solution b = solvers::Create("bnb")->Solve(tiny);
    ASSERT_EQ(a.status, b.status) << "seed " << seed;
    if (a.status != Status::kOptimal) continue;
    EXPECT_NEAR(b.objective, f * a.objective, f * (1e-6 + 1e-6 * std::abs(a.objective))) << "seed " << seed;
    EXPECT_NEAR(formulation::Objective(in, b.plan), a.objective, 1e-5 + 1e-6 * std::abs(a.objective)) << "seed " << seed;
    ASSERT_TRUE(b.bound.has_value());
    EXPECT_LE(*b.bound, b.objective + 1e-15);
  }
}

}  // namespace
}  // namespace overtake
