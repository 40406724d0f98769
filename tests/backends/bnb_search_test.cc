// bnb's search order (solvers/bnb/disjunctive_search.h: splits at holes and lane stretches,
// the relaxation's plan as an incumbent, then branching on the earliest undecided step): a run
// stopped by the node limit is reproducible to the bit, and its plan and bound bracket the
// optimum of the full search.
#include <gtest/gtest.h>

#include <string>

#include "formulation/instance_io.h"
#include "tests/backends/backend_test_support.h"

namespace overtake {
namespace {

using solvers::Status;

const char* const kScenes[] = {
    "data/dense/hard/random-inst-204.json",
    "data/dense/hard/random-inst-351.json",
    "data/dense/hard-paper/single-12-t00513000_cav.ba.21_paper.json",
    "data/dense/hard-safe/cooperative-12-t00182000_cav.ba.7_pass.json",
};

TEST(BnbSearch, NodeLimitedRunsAreReproducibleAndBracketTheOptimum) {
  for (const char* file : kScenes) {
    SCOPED_TRACE(file);
    const formulation::Instance instance = formulation::ReadInstanceFile(file);
    const auto full = solvers::Create("bnb", {{"time_limit_ms", "1e9"}})->Solve(instance);
    ASSERT_EQ(full.status, Status::kOptimal) << full.BriefReport();
    for (const char* limit : {"5", "40", "300"}) {
      SCOPED_TRACE(std::string("node_limit ") + limit);
      const solvers::SettingValues settings{{"time_limit_ms", "1e9"}, {"node_limit", limit}};
      const auto a = solvers::Create("bnb", settings)->Solve(instance);
      const auto b = solvers::Create("bnb", settings)->Solve(instance);
      ASSERT_EQ(a.status, b.status);
      EXPECT_EQ(a.nodes, b.nodes);
      EXPECT_EQ(a.stats.qps_solved, b.stats.qps_solved);
      EXPECT_EQ(a.plan.lane, b.plan.lane);
      EXPECT_EQ(a.plan.u, b.plan.u);
      if (solvers::HasPlan(a.status)) {
        EXPECT_EQ(a.objective, b.objective);
        EXPECT_GE(a.objective, full.objective - testing::AgreementTolerance(full.objective));
      }
      if (a.bound) {
        EXPECT_EQ(*a.bound, *b.bound);
        EXPECT_LE(*a.bound, full.objective + testing::AgreementTolerance(full.objective));
      }
    }
  }
}

}  // namespace
}  // namespace overtake
