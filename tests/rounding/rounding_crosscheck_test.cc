// Every instance of data/instances: both rounding backends against bnb. Every plan passes
// the checker, the bound never exceeds bnb's optimum, no bnb-infeasible instance gets a plan,
// and no status claims more than a heuristic can (never optimal, infeasible or error).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "formulation/feasibility.h"
#include "formulation/instance_io.h"
#include "solvers/registry.h"

namespace overtake::rounding {
namespace {

using solvers::Status;

TEST(RoundingCrosscheck, DataInstancesAgainstBnb) {
  const std::filesystem::path dir = "data/instances";  // tests run in the source directory
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no data/instances";
  std::vector<std::filesystem::path> paths;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  auto bnb = solvers::Create("bnb", {{"time_limit_ms", "30000"}});
  auto ipopt = solvers::Create("ipopt-round", {{"time_limit_ms", "5000"}});
  auto nlopt = solvers::Create("nlopt-round", {{"time_limit_ms", "5000"}});
  int plans = 0, feasible = 0;
  for (const auto& path : paths) {
    const formulation::Instance instance = formulation::ReadInstanceFile(path);
    const solvers::Solution exact = bnb->Solve(instance);
    feasible += solvers::HasPlan(exact.status);
    for (auto* backend : {ipopt.get(), nlopt.get()}) {
      const solvers::Solution s = backend->Solve(instance);
      SCOPED_TRACE(path.filename().string() + " " + s.BriefReport() + " vs " + exact.BriefReport());
      EXPECT_TRUE(s.status == Status::kFeasible || s.status == Status::kNoSolution || s.status == Status::kTimeLimit);
      EXPECT_FALSE(s.exact);
      if (solvers::HasPlan(s.status)) {
        ++plans;
        EXPECT_TRUE(formulation::CheckFeasibility(instance, s.plan).feasible);
      }
      if (exact.status == Status::kInfeasible) {
        EXPECT_FALSE(solvers::HasPlan(s.status));
      }
      if (exact.status == Status::kOptimal) {
        const double tol = 1e-6 + 1e-6 * std::abs(exact.objective);
        if (s.bound) {
          EXPECT_LE(*s.bound, exact.objective + tol);
        }
        if (solvers::HasPlan(s.status)) {
          EXPECT_GE(s.objective, exact.objective - tol);
        }
      }
    }
  }
  // Both backends together should find plans on most feasible instances.
  EXPECT_GE(plans, feasible);  // out of 2 * feasible
}

}  // namespace
}  // namespace overtake::rounding
