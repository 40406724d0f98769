// Hand-made cases of ActiveSetSolver: statuses, certificates, LPs, determinism, settings.
#include <gtest/gtest.h>

#include <cstring>

#include "tests/qp/qp_test_support.h"

namespace overtake::qp::testing {
namespace {

// min 1/2 |x|^2 - x1 - x2 over the box [0, 0.3]^2 and the row x1 + x2 <= 0.5.
QpProblem SmallQp() {
  QpProblem p;
  p.P = Eigen::MatrixXd::Identity(2, 2);
  p.q = Eigen::Vector2d(-1.0, -1.0);
  p.A = Eigen::RowVector2d(1.0, 1.0);
  p.row_lower = Eigen::VectorXd::Constant(1, -kInfinity);
  p.row_upper = Eigen::VectorXd::Constant(1, 0.5);
  p.lower = Eigen::Vector2d::Zero();
  p.upper = Eigen::Vector2d::Constant(0.3);
  return p;
}

TEST(ActiveSetSolver, ResultStartsAsFailure) {
  ActiveSetSolver solver;
  EXPECT_EQ(solver.result().status, QpStatus::kNumericalError);
  EXPECT_EQ(solver.result().message, "Solve was not called");
}

TEST(ActiveSetSolver, SmallQpWithActiveRow) {
  ActiveSetSolver solver;
  const QpResult& r = solver.Solve(SmallQp());
  ASSERT_EQ(r.status, QpStatus::kOptimal) << r.BriefReport();
  EXPECT_NEAR(r.x(0), 0.25, 1e-12);
  EXPECT_NEAR(r.x(1), 0.25, 1e-12);
  EXPECT_NEAR(r.row_duals(0), 0.75, 1e-12);  // at the upper bound: y >= 0
  EXPECT_EQ(r.working_set.rows[0], 1);
  EXPECT_EQ(r.proximal_iterations, 0);
}

TEST(ActiveSetSolver, SwitchedOffRowIsIgnored) {
  QpProblem p = SmallQp();
  p.row_upper(0) = kInfinity;
  ActiveSetSolver solver;
  const QpResult& r = solver.Solve(p);
  ASSERT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_NEAR(r.x(0), 0.3, 1e-12);
  EXPECT_EQ(r.working_set.rows[0], 0);
  EXPECT_EQ(r.working_set.bounds[0], 1);
}

TEST(ActiveSetSolver, EqualityRowsAndFixedVariables) {
  QpProblem p = SmallQp();
  p.row_lower(0) = p.row_upper(0) = 0.4;  // x1 + x2 = 0.4
  p.lower(1) = p.upper(1) = 0.1;          // x2 fixed
  ActiveSetSolver solver;
  const QpResult& r = solver.Solve(p);
  ASSERT_EQ(r.status, QpStatus::kOptimal) << r.BriefReport();
  EXPECT_NEAR(r.x(0), 0.3, 1e-12);
  EXPECT_NEAR(r.x(1), 0.1, 1e-12);
  ExpectKkt(p, r, "equalities");
}

TEST(ActiveSetSolver, ContradictoryRowsAreProvenInfeasible) {
  QpProblem p = SmallQp();
  p.A.resize(2, 2);
  p.A << 1.0, 1.0, 2.0, 2.0;
  p.row_lower = Eigen::Vector2d(0.4, -kInfinity);
  p.row_upper = Eigen::Vector2d(kInfinity, 0.6);  // 2(x1 + x2) <= 0.6 < 0.8
  ActiveSetSolver solver;
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kInfeasible);
  p.lower(0) = 1.0;  // lower > upper
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kInfeasible);
}

TEST(ActiveSetSolver, InconsistentDependentEqualitiesAreInfeasible) {
  QpProblem p = SmallQp();
  p.A.resize(2, 2);
  p.A << 1.0, 1.0, 2.0, 2.0;
  p.row_lower = p.row_upper = Eigen::Vector2d(0.4, 1.0);
  ActiveSetSolver solver;
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kInfeasible);
  p.row_lower(1) = p.row_upper(1) = 0.8;  // consistent: the same hyperplane
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kOptimal);
}

TEST(ActiveSetSolver, IterationLimitIsNotInfeasibility) {
  QpSettings settings;
  settings.max_iterations = 1;
  ActiveSetSolver solver(settings);
  for (int seed = 0; seed < 20; ++seed) {
    const QpStatus status = solver.Solve(Generate(Family::kFeasible, seed)).status;
    EXPECT_NE(status, QpStatus::kInfeasible);
  }
}

TEST(ActiveSetSolver, LpIsSolvedExactly) {
  // max x1 + x2 s.t. x1 + 2 x2 <= 4, 3 x1 + x2 <= 6, x >= 0: vertex (1.6, 1.2), objective -2.8.
  QpProblem p;
  p.P = Eigen::MatrixXd::Zero(2, 2);
  p.q = Eigen::Vector2d(-1.0, -1.0);
  p.A.resize(2, 2);
  p.A << 1.0, 2.0, 3.0, 1.0;
  p.row_lower = Eigen::Vector2d::Constant(-kInfinity);
  p.row_upper = Eigen::Vector2d(4.0, 6.0);
  p.lower = Eigen::Vector2d::Zero();
  p.upper = Eigen::Vector2d::Constant(kInfinity);
  ActiveSetSolver solver;
  const QpResult& r = solver.Solve(p);
  ASSERT_EQ(r.status, QpStatus::kOptimal) << r.BriefReport();
  EXPECT_NEAR(r.x(0), 1.6, 1e-12);
  EXPECT_NEAR(r.x(1), 1.2, 1e-12);
  EXPECT_NEAR(r.objective, -2.8, 1e-12);
  EXPECT_GT(r.proximal_iterations, 0);
  ExpectKkt(p, r, "lp");
}

TEST(ActiveSetSolver, UnboundedLpIsCertified) {
  QpProblem p;
  p.P = Eigen::MatrixXd::Zero(2, 2);
  p.q = Eigen::Vector2d(-1.0, 0.0);
  p.A = Eigen::RowVector2d(1.0, -1.0);  // x1 - x2 <= 1, x2 >= 0: x1 -> infinity along (1, 1)
  p.row_lower = Eigen::VectorXd::Constant(1, -kInfinity);
  p.row_upper = Eigen::VectorXd::Constant(1, 1.0);
  p.lower = Eigen::Vector2d(-kInfinity, 0.0);
  p.upper = Eigen::Vector2d::Constant(kInfinity);
  ActiveSetSolver solver;
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kUnbounded) << solver.result().BriefReport();
}

TEST(ActiveSetSolver, MpcWithAndWithoutSmoothTerm) {
  ActiveSetSolver solver;
  for (const double smooth : {0.0, 0.5}) {
    const QpProblem p = MpcProblem(20, smooth, 4, 3);
    const QpResult& r = solver.Solve(p);
    ASSERT_EQ(r.status, QpStatus::kOptimal) << r.BriefReport();
    EXPECT_EQ(solver.proximal_weight() == 0.0, smooth > 0.0);
    ExpectKkt(p, r, "mpc");
    const nlp::IpoptQpResult reference = SolveReference(p);
    ASSERT_TRUE(IsSolved(reference.status));
    EXPECT_LE(RelativeGap(r.objective, reference.objective), kObjectiveTolerance);
  }
}

TEST(ActiveSetSolver, DeterministicToTheBit) {
  for (const Family family : {Family::kFeasible, Family::kLp, Family::kMpc}) {
    const QpProblem p = Generate(family, 5);
    ActiveSetSolver a, b;
    b.Solve(Generate(Family::kPsd, 1));  // a different history
    const Eigen::VectorXd xa = a.Solve(p).x;
    const Eigen::VectorXd xb = b.Solve(p).x;
    ASSERT_EQ(xa.size(), xb.size());
    EXPECT_EQ(std::memcmp(xa.data(), xb.data(), sizeof(double) * xa.size()), 0) << ToString(family);
  }
}

TEST(ActiveSetSolver, InvalidInputAndSettings) {
  QpProblem p = SmallQp();
  p.q.resize(3);
  ActiveSetSolver solver;
  EXPECT_EQ(solver.Solve(p).status, QpStatus::kInvalidInput);
  QpSettings settings;
  std::string why;
  EXPECT_TRUE(settings.IsValid(&why));
  settings.proximal_weight = 0.0;
  EXPECT_FALSE(settings.IsValid(&why));
  EXPECT_FALSE(why.empty());
  QpProblem indefinite = SmallQp();
  indefinite.P(1, 1) = -1.0;
  EXPECT_EQ(solver.Solve(indefinite).status, QpStatus::kNumericalError);
}

TEST(FromSparse, BuildsSymmetricDenseCopy) {
  const QpProblem p = Generate(Family::kFeasible, 3);
  const QpProblem back = FromSparse(ToSparse(p));
  EXPECT_LE((back.P - p.P).lpNorm<Eigen::Infinity>(), 1e-15);
  EXPECT_EQ(back.A, p.A);
  EXPECT_EQ(back.row_lower, p.row_lower);
  EXPECT_EQ(back.upper, p.upper);
}

}  // namespace
}  // namespace overtake::qp::testing
