// ActiveSetSolver against Ipopt on random convex QPs of every family (fixed seeds).
#include <gtest/gtest.h>

#include <string>

#include "tests/qp/qp_test_support.h"

#ifndef OVERTAKE_QP_CASES_PER_FAMILY
#define OVERTAKE_QP_CASES_PER_FAMILY 20
#endif

namespace overtake::qp::testing {
namespace {

class ActiveSetVsIpopt : public ::testing::TestWithParam<Family> {};

TEST_P(ActiveSetVsIpopt, AgreesOnStatusObjectiveAndKkt) {
  const Family family = GetParam();
  ActiveSetSolver solver;  // one solver for all cases: exercises the Hessian cache across sizes
  int optimal = 0, infeasible = 0;
  for (int seed = 0; seed < OVERTAKE_QP_CASES_PER_FAMILY; ++seed) {
    const QpProblem problem = Generate(family, seed);
    const std::string where = std::string(ToString(family)) + " seed " + std::to_string(seed);
    const nlp::IpoptQpResult reference = SolveReference(WithoutRedundantRows(problem));
    const QpResult& ours = solver.Solve(problem);
    if (family == Family::kInfeasible) {
      EXPECT_EQ(ours.status, QpStatus::kInfeasible) << where << ": " << ours.BriefReport();
      EXPECT_EQ(reference.status, nlp::IpoptQpStatus::kInfeasible) << where << ": " << reference.BriefReport();
      infeasible += ours.status == QpStatus::kInfeasible;
      continue;
    }
    // Status agreement (on MPC problems vehicle rows may contradict each other: both must say so).
    ASSERT_EQ(ours.status == QpStatus::kInfeasible, reference.status == nlp::IpoptQpStatus::kInfeasible)
        << where << ": " << ours.BriefReport() << " vs " << reference.BriefReport();
    if (ours.status == QpStatus::kInfeasible) {
      ++infeasible;
      continue;
    }
    ASSERT_EQ(ours.status, QpStatus::kOptimal) << where << ": " << ours.BriefReport();
    ASSERT_TRUE(IsSolved(reference.status)) << where << ": " << reference.BriefReport();
    ++optimal;
    EXPECT_LE(RelativeGap(ours.objective, reference.objective), kObjectiveTolerance)
        << where << ": ours " << ours.objective << " Ipopt " << reference.objective << ", Ipopt's violation "
        << ToSparse(WithoutRedundantRows(problem)).MaxViolation(reference.x) << ", ours " << ours.primal_residual << "; " << reference.BriefReport();
    ExpectKkt(problem, ours, where);
  }
  RecordProperty("optimal", optimal);
  RecordProperty("infeasible", infeasible);
  if (family != Family::kInfeasible) {
    EXPECT_GT(optimal, OVERTAKE_QP_CASES_PER_FAMILY / 2) << "too few feasible cases";
  }
}

INSTANTIATE_TEST_SUITE_P(Families, ActiveSetVsIpopt,
                         ::testing::Values(Family::kFeasible, Family::kInfeasible, Family::kDegenerate, Family::kLp,
                                           Family::kPsd, Family::kMpc),
                         [](const auto& info) { return std::string(ToString(info.param)); });

}  // namespace
}  // namespace overtake::qp::testing
