// The Ipopt wrapper: statuses mapped honestly, multipliers in the documented convention, no hang.
#include <gtest/gtest.h>

#include "tests/qp/qp_test_support.h"

namespace overtake::qp::testing {
namespace {

TEST(SolveWithIpopt, SolvesAndReportsMultipliers) {
  const QpProblem p = Generate(Family::kFeasible, 1);
  const nlp::IpoptQpResult r = SolveReference(p);
  ASSERT_EQ(r.status, nlp::IpoptQpStatus::kOptimal) << r.BriefReport();
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(r.x.data(), r.x.size());
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(r.row_duals.data(), r.row_duals.size());
  const Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(r.bound_duals.data(), r.bound_duals.size());
  const KktErrors e = CheckKkt(p, x, y, w);
  EXPECT_LE(e.stationarity, 1e-6);
  EXPECT_LE(e.primal, 1e-8);
  EXPECT_LE(e.dual_sign, 1e-6);
}

TEST(SolveWithIpopt, ObjectiveIncludesConstant) {
  formulation::SparseQp qp = ToSparse(Generate(Family::kFeasible, 2));
  const double base = nlp::SolveWithIpopt(qp).objective;
  qp.constant = 10.0;
  EXPECT_NEAR(nlp::SolveWithIpopt(qp).objective, base + 10.0, 1e-6);
}

TEST(SolveWithIpopt, DetectsInfeasibility) {
  const nlp::IpoptQpResult r = SolveReference(Generate(Family::kInfeasible, 3));
  EXPECT_EQ(r.status, nlp::IpoptQpStatus::kInfeasible) << r.BriefReport();
}

TEST(SolveWithIpopt, IterationLimit) {
  nlp::IpoptQpSettings settings;
  settings.max_iterations = 1;
  const nlp::IpoptQpResult r = nlp::SolveWithIpopt(ToSparse(MpcProblem(20, 0.5, 4, 1)), settings);
  EXPECT_EQ(r.status, nlp::IpoptQpStatus::kIterationLimit) << r.BriefReport();
}

TEST(SolveWithIpopt, InvalidInputIsAFailureWithMessage) {
  formulation::SparseQp qp = ToSparse(Generate(Family::kFeasible, 4));
  qp.rows.push_back({qp.num_rows, 0, 1.0});  // row index out of range
  nlp::IpoptQpResult r = nlp::SolveWithIpopt(qp);
  EXPECT_EQ(r.status, nlp::IpoptQpStatus::kFailure);
  EXPECT_NE(r.message.find("out of range"), std::string::npos);
  // Ipopt's own exception (inconsistent bounds) is caught, not thrown.
  qp = ToSparse(Generate(Family::kFeasible, 4));
  qp.row_lower.push_back(1.0);
  qp.row_upper.push_back(0.0);
  qp.num_rows += 1;
  r = nlp::SolveWithIpopt(qp);
  EXPECT_EQ(r.status, nlp::IpoptQpStatus::kFailure) << r.BriefReport();
  nlp::IpoptQpSettings settings;
  settings.tolerance = -1.0;
  EXPECT_EQ(nlp::SolveWithIpopt(qp, settings).status, nlp::IpoptQpStatus::kFailure);
}

}  // namespace
}  // namespace overtake::qp::testing
