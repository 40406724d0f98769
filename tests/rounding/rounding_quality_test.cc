// Heuristic quality of the rounding backends on a fixed instance set, against bnb's optimum.
// The other rounding tests check honesty (feasible plans, valid bounds, statuses); a pipeline
// that keeps the worse of two polished plans is just as honest, only worse. The limits below
// were measured on this set (docs/decisions/rounding.md, "A quality test") and carry a margin;
// gap = (objective - optimum) / max(1, |optimum|), the README's definition.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "formulation/instance_io.h"
#include "solvers/registry.h"

namespace overtake::rounding {
namespace {

using solvers::Status;

// Every 8th file of data/instances (16 of 130; the set spans its scene kinds and weights).
std::vector<std::string> QualitySet() {
  std::vector<std::string> files;
  for (int i = 0; i < 130; i += 8) {
    char name[64];
    std::snprintf(name, sizeof name, "data/instances/inst-%03d.json", i);
    files.push_back(name);
  }
  return files;
}

struct Limits {
  const char* backend;
  int min_plans;        // plans found on the feasible instances of the set
  double max_mean_gap;  // mean gap over the instances with a plan
  double max_gap;       // worst gap
};

class RoundingQuality : public ::testing::TestWithParam<Limits> {};

TEST_P(RoundingQuality, GapsToTheOptimumStayWithinTheMeasuredLimits) {
  const Limits limits = GetParam();
  auto exact = solvers::Create("bnb", {{"time_limit_ms", "20000"}});
  // A time limit far above the solve times, so that the result does not depend on the machine.
  auto backend = solvers::Create(limits.backend, {{"time_limit_ms", "20000"}});
  int feasible = 0, plans = 0;
  double sum = 0.0, worst = 0.0;
  for (const std::string& file : QualitySet()) {
    const formulation::Instance instance = formulation::ReadInstanceFile(file);
    const solvers::Solution optimum = exact->Solve(instance);
    if (optimum.status != Status::kOptimal) continue;
    ++feasible;
    const solvers::Solution s = backend->Solve(instance);
    if (!solvers::HasPlan(s.status)) continue;
    ++plans;
    const double gap = (s.objective - optimum.objective) / std::max(1.0, std::abs(optimum.objective));
    sum += gap;
    worst = std::max(worst, gap);
    RecordProperty(file, std::to_string(gap));
  }
  const double mean = plans > 0 ? sum / plans : 0.0;
  std::printf("%s: %d plans on %d feasible, mean gap %.5f, max gap %.5f\n", limits.backend, plans, feasible, mean,
              worst);
  EXPECT_GE(feasible, 10) << "the set should be mostly feasible";
  EXPECT_GE(plans, limits.min_plans);
  EXPECT_LE(mean, limits.max_mean_gap);
  EXPECT_LE(worst, limits.max_gap);
}

// Measured: both backends 15 plans on the 16 feasible instances, mean gap 0.0131, max 0.104
// (keeping the worse polish: mean 0.063, max 0.457). Limits: one plan fewer, about twice the gaps.
INSTANTIATE_TEST_SUITE_P(Backends, RoundingQuality,
                         ::testing::Values(Limits{"ipopt-round", 14, 0.025, 0.2}, Limits{"nlopt-round", 14, 0.025, 0.2}),
                         [](const auto& info) {
                           std::string name = info.param.backend;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace overtake::rounding
