// The contract every registered backend keeps, one parameterized suite over the registry:
// no plan that fails (C1)-(C4), no objective below the exact optimum, no bound above it,
// honest statuses on infeasible and malformed instances, and determinism.
// Built twice: with 60 random instances per backend (label unit) and with
// OVERTAKE_CONTRACT_INSTANCES = 300 (label crosscheck).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "formulation/feasibility.h"
#include "tests/backends/backend_test_support.h"
#include "tests/support/random_instance.h"
#include "tests/support/scenes.h"

#ifndef OVERTAKE_CONTRACT_INSTANCES
#define OVERTAKE_CONTRACT_INSTANCES 60
#endif

namespace overtake {
namespace {

constexpr std::uint64_t kRandomInstances = OVERTAKE_CONTRACT_INSTANCES;

using solvers::Status;
using test_support::RandomInstanceOptions;
using test_support::SceneKind;
using test_support::WeightChoice;

std::vector<std::string> BackendNames() {
  std::vector<std::string> names;
  for (const auto& info : solvers::ListBackends()) names.push_back(info.name);
  return names;
}

class BackendContract : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<solvers::Backend> Make() const {
    return solvers::Create(GetParam(), {{"time_limit_ms", "10000"}});
  }
};

// Checks one solution against the exact reference optimum of the same instance.
void ExpectConsistentWithReference(const formulation::Instance& instance, const solvers::Solution& got,
                                   const solvers::Solution& reference, bool exact_backend) {
  ASSERT_NE(got.status, Status::kError) << got.message;
  if (reference.status == Status::kInfeasible) {
    EXPECT_FALSE(solvers::HasPlan(got.status)) << got.BriefReport();
    if (exact_backend) {
      EXPECT_EQ(got.status, Status::kInfeasible) << got.BriefReport();
    }
    return;
  }
  ASSERT_EQ(reference.status, Status::kOptimal) << reference.BriefReport();
  const double tol = testing::AgreementTolerance(reference.objective);
  if (got.bound) {
    EXPECT_LE(*got.bound, reference.objective + tol) << got.BriefReport();
  }
  if (!solvers::HasPlan(got.status)) {
    EXPECT_FALSE(exact_backend) << "an exact backend found no plan: " << got.BriefReport();
    EXPECT_NE(got.status, Status::kInfeasible) << "claimed infeasible on a feasible instance";
    return;
  }
  const auto check = formulation::CheckFeasibility(instance, got.plan);
  EXPECT_TRUE(check.feasible) << check.BriefReport();
  EXPECT_GE(got.objective, reference.objective - tol) << got.BriefReport();
  if (got.status == Status::kOptimal) {
    EXPECT_NEAR(got.objective, reference.objective, tol) << got.BriefReport();
  }
  if (exact_backend) {
    EXPECT_EQ(got.status, Status::kOptimal) << got.BriefReport();
  }
}

TEST_P(BackendContract, AgreesWithTheReferenceOnRandomShortHorizons) {
  auto backend = Make();
  for (std::uint64_t seed = 0; seed < kRandomInstances; ++seed) {
    RandomInstanceOptions options;
    options.horizon = 4 + static_cast<int>(seed % 7);  // 4..10
    options.weights = seed % 4 == 0 ? WeightChoice::kZeroSmooth : WeightChoice::kDataSet;
    const auto instance = test_support::RandomInstance(1000 + seed, options);
    SCOPED_TRACE("seed " + std::to_string(1000 + seed) + ", H " + std::to_string(options.horizon));
    const auto reference = testing::ReferenceSolve(instance);
    ExpectConsistentWithReference(instance, backend->Solve(instance), reference, backend->IsExact(instance));
  }
}

TEST_P(BackendContract, NeverFindsAPlanOnInfeasibleInstances) {
  auto backend = Make();
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    RandomInstanceOptions options;
    options.kind = SceneKind::kInfeasible;
    options.horizon = 6 + static_cast<int>(seed % 3);
    const auto instance = test_support::RandomInstance(2000 + seed, options);
    const auto got = backend->Solve(instance);
    EXPECT_FALSE(solvers::HasPlan(got.status)) << got.BriefReport();
    EXPECT_NE(got.status, Status::kError) << got.message;
    if (backend->IsExact(instance)) {
      EXPECT_EQ(got.status, Status::kInfeasible) << got.BriefReport();
    }
  }
  const auto squeezed = test_support::SqueezedMidOvertake(20);
  EXPECT_FALSE(solvers::HasPlan(backend->Solve(squeezed).status));
}

TEST_P(BackendContract, RejectsAMalformedInstanceWithAMessageNamingTheField) {
  auto instance = test_support::LeaderAndOncoming(20);
  instance.vehicles[0].s.pop_back();
  const auto got = Make()->Solve(instance);
  EXPECT_EQ(got.status, Status::kError);
  EXPECT_NE(got.message.find("vehicles[0].s"), std::string::npos) << got.message;
}

TEST_P(BackendContract, IsDeterministic) {
  auto backend = Make();
  const auto instance = test_support::RandomInstance(77, {});
  const auto a = backend->Solve(instance);
  const auto b = backend->Solve(instance);
  ASSERT_EQ(a.status, b.status);
  EXPECT_EQ(a.plan.u, b.plan.u);  // bit for bit
  EXPECT_EQ(a.plan.lane, b.plan.lane);
}

TEST_P(BackendContract, ReportsConsistentSearchStats) {
  auto backend = Make();
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const auto instance = test_support::RandomInstance(300 + seed, {.horizon = 8});
    const auto got = backend->Solve(instance);
    SCOPED_TRACE(got.BriefReport());
    const solvers::SearchStats& stats = got.stats;
    EXPECT_EQ(stats.nodes_explored, got.nodes);
    EXPECT_GE(stats.qps_solved, 0);
    EXPECT_LE(stats.nodes_inherited, stats.nodes_explored);
    if (solvers::HasPlan(got.status)) {
      ASSERT_TRUE(stats.first_incumbent_ms.has_value());
      EXPECT_GE(*stats.first_incumbent_ms, 0.0);
      EXPECT_LE(*stats.first_incumbent_ms, got.solve_time_ms);
      EXPECT_GE(stats.qps_solved, 1);
      // The root bound bounds every plan below the root (enum: of the searched sequences).
      if (stats.root_bound) {
        EXPECT_LE(*stats.root_bound, got.objective + testing::AgreementTolerance(got.objective));
      }
    } else {
      EXPECT_FALSE(stats.first_incumbent_ms.has_value());
    }
    EXPECT_EQ(stats.rounding.has_value(), !backend->IsExact(instance) && GetParam() != "enum");
    if (stats.rounding) {
      EXPECT_EQ(stats.rounding->plan_step.empty(), !solvers::HasPlan(got.status));
    }
    const nlohmann::json line = solvers::SolutionToJson(got, "x");
    ASSERT_TRUE(line.contains("stats"));
    EXPECT_EQ(line["stats"]["nodes_explored"], got.nodes);
    EXPECT_EQ(line["stats"]["qps_solved"], stats.qps_solved);
    EXPECT_EQ(line["stats"]["qp_iterations"], stats.qp_iterations);
    // CPU time of the solving thread: counted, and never more than the wall time it ran in
    // (1 ms of slack for the clocks' resolution).
    EXPECT_GE(got.cpu_time_ms, 0.0);
    EXPECT_LE(got.cpu_time_ms, got.solve_time_ms + 1.0);
    EXPECT_EQ(line["cpu_time_ms"], got.cpu_time_ms);
    // Every solved QP but a warm-started one that held at once takes an iteration.
    if (GetParam() == "bnb" && stats.qps_solved > 0) {
      EXPECT_GE(stats.qp_iterations, 1);
    }
    EXPECT_EQ(line["stats"].contains("rounding"), stats.rounding.has_value());
  }
}

INSTANTIATE_TEST_SUITE_P(AllBackends, BackendContract, ::testing::ValuesIn(BackendNames()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace overtake
