// Warm starts change the work, never the answer: from a problem's own optimal working set, from a
// branch-and-bound parent (same problem, fewer rows switched on), from garbage, from a primal guess.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "tests/qp/qp_test_support.h"

namespace overtake::qp::testing {
namespace {

constexpr int kCasesPerFamily = 300;

class WarmStart : public ::testing::TestWithParam<Family> {};

TEST_P(WarmStart, GivesTheColdAnswer) {
  const Family family = GetParam();
  std::mt19937_64 rng(42);
  ActiveSetSolver cold_solver, warm_solver;
  int fewer_iterations = 0, compared = 0;
  for (int seed = 0; seed < kCasesPerFamily; ++seed) {
    const QpProblem problem = Generate(family, seed);
    const std::string where = std::string(ToString(family)) + " seed " + std::to_string(seed);
    const QpResult cold = cold_solver.Solve(problem);

    const QpResult& own = warm_solver.Solve(problem, &cold.working_set);
    ExpectSameAnswer(problem, own, cold, where + " (own working set)");
    if (cold.status == QpStatus::kOptimal && cold.proximal_iterations == 0) {
      EXPECT_EQ(own.iterations, 0) << where << ": the optimal working set needs no change";
    }

    const QpProblem parent = Parent(problem, rng);
    const WorkingSet parent_set = warm_solver.Solve(parent).working_set;
    const QpResult& child = warm_solver.Solve(problem, &parent_set);
    ExpectSameAnswer(problem, child, cold, where + " (parent working set)");
    if (cold.status == QpStatus::kOptimal) {
      ++compared;
      fewer_iterations += child.iterations <= cold.iterations;
    }

    WorkingSet garbage = cold.working_set;
    for (auto& side : garbage.bounds) side = static_cast<signed char>(static_cast<int>(rng() % 3) - 1);
    for (auto& side : garbage.rows) side = static_cast<signed char>(static_cast<int>(rng() % 3) - 1);
    ExpectSameAnswer(problem, warm_solver.Solve(problem, &garbage), cold, where + " (random working set)");

    if (cold.status == QpStatus::kOptimal) {
      const Eigen::VectorXd guess = cold.x;
      ExpectSameAnswer(problem, warm_solver.Solve(problem, nullptr, &guess), cold, where + " (primal guess)");
    }
  }
  // A child warm-started from its parent should rarely need more work than a cold solve.
  EXPECT_GE(fewer_iterations, compared * 3 / 4) << ToString(family);
}

INSTANTIATE_TEST_SUITE_P(Families, WarmStart,
                         ::testing::Values(Family::kFeasible, Family::kInfeasible, Family::kDegenerate, Family::kLp,
                                           Family::kPsd, Family::kMpc),
                         [](const auto& info) { return std::string(ToString(info.param)); });

// Branch-and-bound shape: switching MPC vehicle rows on one at a time, each child from its parent.
TEST(WarmStartChain, MpcRowsSwitchedOnOneByOne) {
  for (const double smooth : {0.0, 0.5}) {
    const QpProblem full = MpcProblem(20, smooth, 6, 7);
    QpProblem node = full;
    const int H = full.num_variables();
    for (int r = H; r < full.num_rows(); ++r) node.row_lower(r) = -kInfinity, node.row_upper(r) = kInfinity;
    ActiveSetSolver solver, cold_solver;
    WorkingSet parent = solver.Solve(node).working_set;
    for (int r = H; r < full.num_rows(); ++r) {
      node.row_lower(r) = full.row_lower(r);
      node.row_upper(r) = full.row_upper(r);
      const QpResult& warm = solver.Solve(node, &parent);
      ExpectSameAnswer(node, warm, cold_solver.Solve(node), "row " + std::to_string(r));
      parent = warm.working_set;
    }
  }
}

}  // namespace
}  // namespace overtake::qp::testing
