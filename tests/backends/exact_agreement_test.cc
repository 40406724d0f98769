// The two exact backends check each other: `bnb` (branching on lane-and-gap options with a
// dominance rule) and `enum` over every lane sequence (branching on single disjunction
// sides) share only the QP solver, which is itself checked against Ipopt.
#include <algorithm>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "formulation/feasibility.h"
#include "formulation/instance_io.h"
#include "tests/backends/backend_test_support.h"
#include "tests/support/random_instance.h"
#include "tests/support/scenes.h"

namespace overtake {
namespace {

using solvers::Status;
using test_support::RandomInstanceOptions;
using test_support::SceneKind;
using test_support::WeightChoice;

// Returns whether the optimum uses the oncoming lane (so that a suite can show it is not
// made of trivial stay-in-lane instances).
bool ExpectAgreement(const formulation::Instance& instance, const std::string& label) {
  SCOPED_TRACE(label);
  const auto reference = testing::ReferenceSolve(instance);
  const auto got = solvers::Create("bnb", {{"time_limit_ms", "1e9"}})->Solve(instance);
  EXPECT_EQ(got.status, reference.status) << got.BriefReport() << " vs " << reference.BriefReport();
  if (got.status != Status::kOptimal || reference.status != Status::kOptimal) return false;
  const double tol = testing::AgreementTolerance(reference.objective);
  EXPECT_NEAR(got.objective, reference.objective, tol);
  if (!got.bound) {
    ADD_FAILURE() << "an optimal bnb result without a bound";
    return false;
  }
  EXPECT_LE(*got.bound, got.objective + 1e-9);
  EXPECT_GE(*got.bound, got.objective - tol);
  return std::find(got.plan.lane.begin(), got.plan.lane.end(), 1) != got.plan.lane.end();
}

// 320 instances with H = 4..10: traffic, hard two-leader and dense-oncoming scenes, infeasible ones.
TEST(ExactAgreement, BnbEqualsFullEnumerationOnShortHorizons) {
  const SceneKind kinds[] = {SceneKind::kTraffic, SceneKind::kTraffic, SceneKind::kTwoLeaders,
                             SceneKind::kDenseOncoming, SceneKind::kTraffic, SceneKind::kInfeasible,
                             SceneKind::kTraffic, SceneKind::kTwoLeaders};
  int overtaking = 0;
  for (std::uint64_t seed = 0; seed < 320; ++seed) {
    RandomInstanceOptions options;
    options.horizon = 4 + static_cast<int>(seed % 7);
    options.kind = kinds[seed % 8];
    options.weights = WeightChoice::kDataSet;
    overtaking += ExpectAgreement(test_support::RandomInstance(seed, options),
                                  "seed " + std::to_string(seed) + " H " + std::to_string(options.horizon) + " " +
                                      std::string(test_support::ToString(options.kind)));
  }
  RecordProperty("optima_using_the_oncoming_lane", overtaking);
  EXPECT_GE(overtaking, 32) << "the random set should exercise overtaking optima";
}

// weights.smooth = 0: every node relaxation is an LP.
TEST(ExactAgreement, BnbEqualsFullEnumerationWithoutSmoothing) {
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    RandomInstanceOptions options;
    options.horizon = 4 + static_cast<int>(seed % 7);
    options.kind = seed % 3 == 0 ? SceneKind::kTwoLeaders : SceneKind::kTraffic;
    options.weights = WeightChoice::kZeroSmooth;
    ExpectAgreement(test_support::RandomInstance(5000 + seed, options), "zero-smooth seed " + std::to_string(5000 + seed));
  }
}

// Paper-sized instances, generated and dumped from the simulation: bnb is never worse than
// the default (two-switch) enumeration, and its bound certifies its objective.
void ExpectNeverWorseThanDefaultEnumeration(const std::string& dir) {
  const auto instances = testing::ReadInstanceDirectory(dir);
  EXPECT_GE(instances.size(), 100u);
  for (std::size_t i = 0; i < instances.size(); ++i) {
    SCOPED_TRACE(dir + " #" + std::to_string(i));
    const auto& instance = instances[i];
    const auto got = solvers::Create("bnb", {{"time_limit_ms", "1e9"}})->Solve(instance);
    const auto heuristic = solvers::Create("enum", {{"time_limit_ms", "1e9"}})->Solve(instance);
    ASSERT_TRUE(got.status == Status::kOptimal || got.status == Status::kInfeasible) << got.BriefReport();
    if (got.status == Status::kInfeasible) {
      EXPECT_FALSE(solvers::HasPlan(heuristic.status));
      continue;
    }
    EXPECT_LE(*got.bound, got.objective + 1e-9);
    EXPECT_GE(*got.bound, got.objective - testing::AgreementTolerance(got.objective));
    if (solvers::HasPlan(heuristic.status)) {
      EXPECT_LE(got.objective, heuristic.objective + testing::AgreementTolerance(got.objective));
    }
  }
}

TEST(ExactAgreement, BnbIsNeverWorseThanDefaultEnumerationOnTheDataSet) {
  ExpectNeverWorseThanDefaultEnumeration("data/instances");
}

TEST(ExactAgreement, BnbIsNeverWorseThanDefaultEnumerationOnSimulationDumps) {
  ExpectNeverWorseThanDefaultEnumeration("data/sim-instances/h20");
}

// The hard closed-loop sets (data/dense/README.md): `enum` over every sequence with at most k
// lane switches, k the switches of bnb's plan (at least 2), holds bnb's plan, so its optimum must
// equal bnb's objective (no plan with k switches beats an exact optimum, and bnb's plan is one of
// them); an infeasible instance has no plan of any switch count. (`enum` over all 2^20 sequences
// takes up to a minute per instance here.)
void ExpectEnumerationReachesTheOptimum(const std::string& dir) {
  const auto instances = testing::ReadInstanceDirectory(dir);
  EXPECT_GE(instances.size(), 40u);
  for (std::size_t i = 0; i < instances.size(); ++i) {
    SCOPED_TRACE(dir + " #" + std::to_string(i));
    const auto& instance = instances[i];
    const auto got = solvers::Create("bnb", {{"time_limit_ms", "1e9"}})->Solve(instance);
    ASSERT_TRUE(got.status == Status::kOptimal || got.status == Status::kInfeasible) << got.BriefReport();
    int switches = 0;
    for (int j = 0; j < instance.horizon; ++j)
      switches += got.status == Status::kOptimal && got.plan.lane[j] != (j == 0 ? instance.ego.lane : got.plan.lane[j - 1]);
    const auto reference = testing::ReferenceEnumeration(std::max(2, switches))->Solve(instance);
    if (got.status == Status::kInfeasible) {
      EXPECT_FALSE(solvers::HasPlan(reference.status)) << reference.BriefReport();
      continue;
    }
    ASSERT_TRUE(solvers::HasPlan(reference.status)) << reference.BriefReport();
    EXPECT_NEAR(got.objective, reference.objective, testing::AgreementTolerance(got.objective));
    ASSERT_TRUE(got.bound.has_value());
    EXPECT_LE(*got.bound, got.objective + 1e-9);
    EXPECT_GE(*got.bound, got.objective - testing::AgreementTolerance(got.objective));
  }
}

TEST(ExactAgreement, EnumerationReachesBnbsOptimumOnTheHardSafeProfileSet) {
  ExpectEnumerationReachesTheOptimum("data/dense/hard-safe");
}

TEST(ExactAgreement, EnumerationReachesBnbsOptimumOnThePaperProfileHardSet) {
  ExpectEnumerationReachesTheOptimum("data/dense/hard-paper");
}

TEST(ExactAgreement, EnumerationReachesBnbsOptimumOnTheDenseHardSet) {
  ExpectEnumerationReachesTheOptimum("data/dense/hard");
}

// Instances dumped from closed-loop runs with a 10-step horizon, all three modes: bnb equals
// the enumeration of all 2^10 lane sequences.
TEST(ExactAgreement, BnbEqualsFullEnumerationOnSimulationDumps) {
  const auto instances = testing::ReadInstanceDirectory("data/sim-instances/h10");
  EXPECT_GE(instances.size(), 200u);
  int overtaking = 0;
  for (std::size_t i = 0; i < instances.size(); ++i)
    overtaking += ExpectAgreement(instances[i], "data/sim-instances/h10 #" + std::to_string(i));
  EXPECT_GE(overtaking, 50);
}

// The same with H = 12 (4096 lane sequences each), at 4 and 10 veh/min.
TEST(ExactAgreement, BnbEqualsFullEnumerationOnLongerSimulationDumps) {
  const auto instances = testing::ReadInstanceDirectory("data/sim-instances/h12");
  EXPECT_GE(instances.size(), 300u);
  int overtaking = 0;
  for (std::size_t i = 0; i < instances.size(); ++i)
    overtaking += ExpectAgreement(instances[i], "data/sim-instances/h12 #" + std::to_string(i));
  EXPECT_GE(overtaking, 100);
}

// Two slow leaders 50 m apart and a clear oncoming lane: the optimum passes the first,
// returns between them, and goes out again for the second (00000111111100011111 here),
// which needs three lane switches. The default enumeration (two) must say it is not exact.
TEST(ExactAgreement, TwoBlockOptimumIsBeyondTwoSwitchEnumeration) {
  formulation::Instance instance = test_support::EmptyRoad(20, 15.0);
  instance.vehicles.push_back(test_support::ConstantSpeedVehicle("own.lead1", 0, 40.0, 10.0, 20, 0.5));
  instance.vehicles.push_back(test_support::ConstantSpeedVehicle("own.lead2", 0, 90.0, 10.0, 20, 0.5));
  instance.vehicles.push_back(test_support::ConstantSpeedVehicle("onc.1", 1, 400.0, 12.0, 20, 0.5));
  instance.vehicles.push_back(test_support::ConstantSpeedVehicle("onc.2", 1, 700.0, 12.0, 20, 0.5));
  const auto exact = solvers::Create("bnb")->Solve(instance);
  ASSERT_EQ(exact.status, Status::kOptimal) << exact.BriefReport();
  int blocks = 0;
  for (int j = 0; j < 20; ++j) blocks += exact.plan.lane[j] == 1 && (j == 0 || exact.plan.lane[j - 1] == 0);
  EXPECT_EQ(blocks, 2);
  const auto two_switch = solvers::Create("enum")->Solve(instance);
  ASSERT_EQ(two_switch.status, Status::kFeasible) << two_switch.BriefReport();
  EXPECT_FALSE(two_switch.exact);
  EXPECT_GT(two_switch.objective, exact.objective + 1.0);
  const auto three_switch = solvers::Create("enum", {{"max_switches", "3"}})->Solve(instance);
  EXPECT_NEAR(three_switch.objective, exact.objective, testing::AgreementTolerance(exact.objective));
}

// A limit stops the search: a plan with status `feasible` and a valid bound, or `time_limit`.
TEST(ExactAgreement, LimitedSearchReportsFeasibleOrTimeLimitNeverAWrongStatus) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    RandomInstanceOptions options;
    options.kind = seed % 2 ? SceneKind::kTwoLeaders : SceneKind::kDenseOncoming;
    const auto instance = test_support::RandomInstance(9000 + seed, options);
    const auto full = solvers::Create("bnb", {{"time_limit_ms", "1e9"}})->Solve(instance);
    for (const char* limit : {"1", "3", "20"}) {
      const auto got = solvers::Create("bnb", {{"node_limit", limit}})->Solve(instance);
      SCOPED_TRACE(std::string("seed ") + std::to_string(9000 + seed) + " node_limit " + limit);
      if (full.status == Status::kInfeasible) {
        EXPECT_TRUE(got.status == Status::kInfeasible || got.status == Status::kTimeLimit) << got.BriefReport();
        continue;
      }
      ASSERT_TRUE(got.status == Status::kOptimal || got.status == Status::kFeasible ||
                  got.status == Status::kTimeLimit)
          << got.BriefReport();
      if (got.bound) {
        EXPECT_LE(*got.bound, full.objective + testing::AgreementTolerance(full.objective));
      }
      if (got.status == Status::kOptimal) {
        EXPECT_NEAR(got.objective, full.objective, testing::AgreementTolerance(full.objective));
      }
      if (got.status == Status::kFeasible) {
        EXPECT_GE(got.objective, full.objective - 1e-6);
      }
    }
    const auto timed = solvers::Create("bnb", {{"time_limit_ms", "1e-6"}})->Solve(instance);
    EXPECT_TRUE(timed.status == Status::kTimeLimit || timed.status == Status::kFeasible ||
                timed.status == Status::kOptimal || timed.status == Status::kInfeasible)
        << timed.BriefReport();
    if (timed.status == Status::kInfeasible) {
      EXPECT_EQ(full.status, Status::kInfeasible);
    }
  }
}

// A warm start seeds the pruning but never changes the optimum; a bad one is ignored.
TEST(ExactAgreement, WarmStartChangesWorkNotTheAnswer) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const auto instance = test_support::RandomInstance(300 + seed, {});
    auto bnb = solvers::Create("bnb");
    const auto cold = bnb->Solve(instance);
    if (cold.status != Status::kOptimal) continue;
    solvers::SolveOptions options;
    options.warm_start = &cold.plan;
    const auto warm = bnb->Solve(instance, options);
    ASSERT_EQ(warm.status, Status::kOptimal);
    EXPECT_NEAR(warm.objective, cold.objective, testing::AgreementTolerance(cold.objective));
    EXPECT_LE(warm.nodes, cold.nodes);
    const formulation::Plan bad = test_support::ConstantPlan(instance.horizon, 99.0, 1);
    options.warm_start = &bad;
    EXPECT_NEAR(bnb->Solve(instance, options).objective, cold.objective, testing::AgreementTolerance(cold.objective));
  }
}

}  // namespace
}  // namespace overtake
