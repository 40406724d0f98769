// The exact backends give the same answers on either node-QP path (solver.<backend>.qp =
// dense | sparse): same status, objective within the agreement tolerance, feasible plans, on
// the public data set, the simulation dumps and random instances over horizons (infeasible
// ones included).
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "formulation/feasibility.h"
#include "formulation/instance_io.h"
#include "tests/backends/backend_test_support.h"
#include "tests/support/random_instance.h"

namespace overtake {
namespace {

using solvers::Status;

struct Tally {
  int plans = 0, infeasible = 0;  // results with a plan (optimal, or feasible for enum's default); infeasible
};

void ExpectSameOnBothPaths(const std::string& backend, const formulation::Instance& instance, const std::string& label,
                           Tally* tally, const solvers::SettingValues& extra = {}) {
  SCOPED_TRACE(label);
  solvers::SettingValues dense_settings = extra, sparse_settings = extra;
  dense_settings["time_limit_ms"] = sparse_settings["time_limit_ms"] = "1e9";
  dense_settings["qp"] = "dense";
  sparse_settings["qp"] = "sparse";
  const auto dense = solvers::Create(backend, dense_settings)->Solve(instance);
  const auto sparse = solvers::Create(backend, sparse_settings)->Solve(instance);
  ASSERT_EQ(sparse.status, dense.status) << sparse.BriefReport() << " vs " << dense.BriefReport();
  if (dense.status == Status::kInfeasible) ++tally->infeasible;
  if (!solvers::HasPlan(dense.status)) return;
  ++tally->plans;
  EXPECT_NEAR(sparse.objective, dense.objective, testing::AgreementTolerance(dense.objective));
  const auto check = formulation::CheckFeasibility(instance, sparse.plan);
  EXPECT_TRUE(check.feasible) << check.message;
}

TEST(QpPathAgreement, BnbOnTheDataSet) {
  Tally tally;
  for (const std::string dir : {"data/instances", "data/sim-instances/h20"}) {
    const auto instances = testing::ReadInstanceDirectory(dir);
    EXPECT_GE(instances.size(), 100u);
    for (std::size_t i = 0; i < instances.size(); ++i)
      ExpectSameOnBothPaths("bnb", instances[i], dir + " #" + std::to_string(i), &tally);
  }
  EXPECT_GE(tally.plans, 200);
  EXPECT_GE(tally.infeasible, 1);
}

// H = 5..80 over a fixed 10 s (dt = 10 s / H; infeasible scenes, built for Ts = 0.5 s, keep it),
// traffic, hard and infeasible scenes, the data set's weights.
TEST(QpPathAgreement, BnbAndEnumOverHorizons) {
  const int horizons[] = {5, 10, 20, 40, 80};
  const test_support::SceneKind kinds[] = {test_support::SceneKind::kTraffic, test_support::SceneKind::kTwoLeaders,
                                           test_support::SceneKind::kInfeasible, test_support::SceneKind::kTraffic,
                                           test_support::SceneKind::kDenseOncoming};
  Tally bnb, enumeration;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    test_support::RandomInstanceOptions options;
    options.horizon = horizons[seed % 5];
    options.kind = kinds[(seed / 5) % 5];
    options.dt = options.kind == test_support::SceneKind::kInfeasible ? 0.5 : 10.0 / options.horizon;
    options.weights = test_support::WeightChoice::kDataSet;
    const auto instance = test_support::RandomInstance(9000 + seed, options);
    const std::string label = "seed " + std::to_string(9000 + seed) + " H " + std::to_string(options.horizon) + " " +
                              std::string(test_support::ToString(options.kind));
    ExpectSameOnBothPaths("bnb", instance, "bnb " + label, &bnb);
    if (options.horizon <= 20) ExpectSameOnBothPaths("enum", instance, "enum " + label, &enumeration);
  }
  EXPECT_GE(bnb.plans, 25);
  EXPECT_GE(bnb.infeasible, 5);
  EXPECT_GE(enumeration.plans, 10);
}

}  // namespace
}  // namespace overtake
