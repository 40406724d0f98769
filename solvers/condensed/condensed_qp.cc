#include "solvers/condensed/condensed_qp.h"

#include <limits>

namespace overtake::solvers {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

CondensedQp::CondensedQp(const formulation::Instance& instance, int extra_rows)
    : horizon_(instance.horizon),
      dt_(instance.dt),
      s_const_(instance.ego.s + instance.dt * instance.ego.v / 2.0),
      constant_(instance.weights.smooth * instance.ego.v * instance.ego.v) {
  const int n = horizon_;
  const double v0 = instance.ego.v;
  const formulation::Weights& w = instance.weights;
  const formulation::Limits& lim = instance.limits;
  qp::QpProblem& p = problem_;

  // P = 2γ3 L'L with L lower bidiagonal (1 on the diagonal, -1 below): tridiagonal.
  p.P = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    p.P(j, j) = 2.0 * w.smooth * (j + 1 < n ? 2.0 : 1.0);
    if (j + 1 < n) p.P(j, j + 1) = p.P(j + 1, j) = -2.0 * w.smooth;
  }
  p.q = Eigen::VectorXd::Constant(n, -w.speed);
  p.q(0) -= 2.0 * w.smooth * v0;
  p.lower = Eigen::VectorXd::Zero(n);
  p.upper = Eigen::VectorXd::Constant(n, lim.v_max);

  const int m = n + extra_rows;
  p.A = Eigen::MatrixXd::Zero(m, n);
  p.row_lower = Eigen::VectorXd::Constant(m, -kInf);
  p.row_upper = Eigen::VectorXd::Constant(m, kInf);
  for (int j = 0; j < n; ++j) {
    p.A(j, j) = 1.0;
    if (j > 0) p.A(j, j - 1) = -1.0;
    const double shift = j == 0 ? v0 : 0.0;
    p.row_lower(j) = lim.a_min * dt_ + shift;
    p.row_upper(j) = lim.a_max * dt_ + shift;
  }
}

double CondensedQp::Position(int j, const Eigen::VectorXd& u) const {
  double s = s_const_ + dt_ / 2.0 * u(j - 1);
  for (int i = 0; i < j - 1; ++i) s += dt_ * u(i);
  return s;
}

void CondensedQp::SetPositionRow(int r, int j, double ego_speed_coeff, double lower, double upper) {
  auto row = problem_.A.row(r);
  row.setZero();
  for (int i = 0; i < j - 1; ++i) row(i) = dt_;
  row(j - 1) = dt_ / 2.0 + ego_speed_coeff;
  problem_.row_lower(r) = lower - s_const_;
  problem_.row_upper(r) = upper - s_const_;
}

void CondensedQp::ClearRow(int r) {
  problem_.A.row(r).setZero();
  problem_.row_lower(r) = -kInf;
  problem_.row_upper(r) = kInf;
}

}  // namespace overtake::solvers
