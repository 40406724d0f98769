// A `unit` slice of the exact agreement suite (exact_agreement_test.cc, label crosscheck):
// a few simulation dumps and scenes of data/dense/hard on which a wrong pruning rule in `bnb`
// was seen to change a result (docs/decisions/core.md, "The exact slice"). Two oracles, neither
// of them `bnb`'s own:
//   - the optimum of `enum` over every lane sequence (H = 10, 12), or at H = 20 the best plan
//     with at most `max_switches` lane switches, which no exact optimum may exceed;
//   - the certificate: an `optimal` result's bound is a lower bound within the stated gap,
//     objective - (1e-6 + 1e-6 |objective|) <= bound <= objective (docs/formulation.md, "Results").
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "formulation/instance_io.h"
#include "tests/backends/backend_test_support.h"

namespace overtake {
namespace {

using solvers::Status;

// docs/formulation.md's default gap: `optimal` is within 1e-6 + 1e-6 |f| of the minimum.
double StatedGap(double objective) { return 1e-6 + 1e-6 * std::abs(objective); }

solvers::Solution SolveBnb(const formulation::Instance& instance) {
  return solvers::Create("bnb", {{"time_limit_ms", "1e9"}})->Solve(instance);
}

// The bound of an optimal result certifies its objective.
void ExpectCertified(const solvers::Solution& s) {
  ASSERT_TRUE(s.bound.has_value()) << "an optimal result without a bound";
  EXPECT_LE(*s.bound, s.objective + 1e-9);
  EXPECT_GE(*s.bound, s.objective - StatedGap(s.objective)) << "the bound does not certify the objective";
}

// Short horizons: bnb equals the enumeration of all 2^H lane sequences.
TEST(ExactSlice, BnbEqualsFullEnumerationOnHardShortHorizonDumps) {
  for (const char* file : {
           "data/sim-instances/h10/single-t0001920_cav.ba.5.json",
           "data/sim-instances/h12/cooperative-10-t0001905_cav.ba.10.json",
           "data/sim-instances/h12/cooperative-4-t0002595_cav.ba.10.json",
           "data/sim-instances/h12/global-10-t0001920_cav.ab.10.json",
           "data/sim-instances/h12/single-10-t0001845_cav.ab.7.json",
       }) {
    SCOPED_TRACE(file);
    const formulation::Instance instance = formulation::ReadInstanceFile(file);
    const solvers::Solution got = SolveBnb(instance);
    const solvers::Solution reference = testing::ReferenceSolve(instance);
    ASSERT_EQ(got.status, reference.status) << got.BriefReport() << " vs " << reference.BriefReport();
    if (got.status != Status::kOptimal) continue;
    EXPECT_NEAR(got.objective, reference.objective, testing::AgreementTolerance(reference.objective));
    ExpectCertified(got);
  }
}

// The paper's horizon on the hard set: never worse than a bounded-switch enumeration.
// max_switches: enough for the scene's optimum (4 for the two-block optimum of the first).
TEST(ExactSlice, BnbIsNeverWorseThanEnumerationOnHardScenes) {
  struct Scene {
    const char* file;
    int max_switches;
  };
  for (const Scene& scene : {
           Scene{"data/dense/hard/global-14-t0000765_cav.ab.5_pass.json", 4},
           Scene{"data/dense/hard/random-inst-091.json", 2},
           Scene{"data/dense/hard/global-10-t0001115_cav.ba.3_pass.json", 2},
           Scene{"data/dense/hard/global-12-t0002390_cav.ab.14_pass.json", 2},
           Scene{"data/dense/hard/global-14-t0002145_cav.ba.11_pass.json", 2},  // infeasible
           // A closed-loop scene (paper profile, single, flow 12, seed 2, 157.5 s) whose optimum, a
           // return to the oncoming lane at step 11, a root presolve once cut (-183.23 for -183.78).
           Scene{"tests/backends/data/joint-reach-cut-single-12-t00157500_cav.ba.1_paper.json", 3},
           // The scenes of the closed-loop hard sets where bnb splits most (a return to the own
           // lane between two oncoming blocks in the first).
           Scene{"data/dense/hard-paper/single-12-t00513000_cav.ba.21_paper.json", 4},
           Scene{"data/dense/hard-safe/cooperative-12-t00182000_cav.ba.7_pass.json", 2},
       }) {
    const char* file = scene.file;
    SCOPED_TRACE(file);
    const formulation::Instance instance = formulation::ReadInstanceFile(file);
    const solvers::Solution got = SolveBnb(instance);
    ASSERT_TRUE(got.status == Status::kOptimal || got.status == Status::kInfeasible) << got.BriefReport();
    const solvers::Solution heuristic = testing::ReferenceEnumeration(scene.max_switches)->Solve(instance);
    if (got.status == Status::kInfeasible) {
      EXPECT_FALSE(solvers::HasPlan(heuristic.status)) << heuristic.BriefReport();
      continue;
    }
    ExpectCertified(got);
    if (solvers::HasPlan(heuristic.status)) {
      EXPECT_LE(got.objective, heuristic.objective + testing::AgreementTolerance(got.objective));
    }
  }
}

}  // namespace
}  // namespace overtake
