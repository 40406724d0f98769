// The seed cache of the dual active-set method (solvers/qp/dual_active_set.h): branch-and-bound
// siblings warm-start from one parent working set with the same P and the same row normals, so
// every sibling after the first copies the cached factorization instead of rebuilding it, and
// only its bounds (and q) are new. Each sibling's answer must be the cold answer of that sibling.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "tests/qp/qp_test_support.h"

namespace overtake::qp::testing {
namespace {

constexpr int kCasesPerFamily = 150;
constexpr int kSiblings = 4;

// A sibling of `problem`: the same P and A, its feasible set moved by a random d (row bounds
// by A d, variable bounds by d), so that it is feasible exactly when `problem` is, even with
// duplicated rows; q perturbed too.
QpProblem Sibling(const QpProblem& problem, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> shift(-1.0, 1.0);
  QpProblem sibling = problem;
  Eigen::VectorXd d(problem.num_variables());
  for (int i = 0; i < d.size(); ++i) d(i) = shift(rng);
  const Eigen::VectorXd row_shift = problem.A * d;
  auto move = [](double& bound, double by) {
    if (std::isfinite(bound)) bound += by;
  };
  for (int r = 0; r < sibling.num_rows(); ++r) {
    move(sibling.row_lower(r), row_shift(r));
    move(sibling.row_upper(r), row_shift(r));
  }
  for (int i = 0; i < sibling.num_variables(); ++i) {
    move(sibling.lower(i), d(i));
    move(sibling.upper(i), d(i));
    sibling.q(i) += 0.1 * shift(rng);
  }
  return sibling;
}

class SiblingCache : public ::testing::TestWithParam<Family> {};

TEST_P(SiblingCache, EverySiblingGetsItsColdAnswer) {
  const Family family = GetParam();
  std::mt19937_64 rng(7);
  int optimal = 0;
  for (int seed = 0; seed < kCasesPerFamily; ++seed) {
    const QpProblem problem = Generate(family, seed);
    ActiveSetSolver warm_solver;
    const WorkingSet parent_set = warm_solver.Solve(Parent(problem, rng)).working_set;
    for (int k = 0; k < kSiblings; ++k) {
      const QpProblem sibling = Sibling(problem, rng);
      const std::string where = std::string(ToString(family)) + " seed " + std::to_string(seed) + " sibling " +
                                std::to_string(k);
      // Cold in a fresh solver: no cache of any earlier solve can reach it.
      const QpResult cold = ActiveSetSolver().Solve(sibling);
      ExpectSameAnswer(sibling, warm_solver.Solve(sibling, &parent_set), cold, where);
      optimal += cold.status == QpStatus::kOptimal;
    }
  }
  // The siblings must mostly be solvable, or the comparison says little.
  EXPECT_GE(optimal, kCasesPerFamily * kSiblings / 4) << ToString(family);
}

// The families with a positive definite P, where the dual method runs without proximal steps
// and the seed cache is what a branch-and-bound child meets; kMpc is the node QP's shape.
INSTANTIATE_TEST_SUITE_P(Families, SiblingCache,
                         ::testing::Values(Family::kFeasible, Family::kDegenerate, Family::kMpc),
                         [](const auto& info) { return std::string(ToString(info.param)); });

}  // namespace
}  // namespace overtake::qp::testing
