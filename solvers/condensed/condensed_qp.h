// The continuous part of the MI-MPC in the speeds u(1..H) alone ("condensed": the
// positions are eliminated through the trapezoid rule):
//
//   minimize 1/2 u'Pu + q'u + constant,   P = 2γ3 L'L,  q = -γ1·1 - 2γ3 v0 e1,  constant = γ3 v0²
//   (L u)_j = u(j) - u(j-1) with u(0) = v0 folded into the rate row bounds,
//   (C1)  0 <= u(j) <= v̄                             variable bounds
//   (C2)  A_min Ts <= (L u)_j + [j=1] (-v0) <= A_max Ts  one row per step
//   s(j) = s_const + α_j·u,  s_const = s0 + Ts v0 / 2,  α_ji = Ts (i < j), Ts/2 (i = j), 0 (i > j).
//
// For fixed lanes and disjunction sides, every (C3)/(C4) constraint is one more row
// α_j·u ± f e_j·u ⋛ bound, so the whole per-sequence problem is this QP plus rows.
// The lane cost γ2 Σ D(j) is constant for fixed D and is not part of it.
#pragma once

#include <Eigen/Core>

#include "formulation/instance.h"
#include "solvers/qp/qp_problem.h"

namespace overtake::solvers {

class CondensedQp {
 public:
  // `extra_rows` rows after the H rate rows are reserved, all inactive (±infinity).
  CondensedQp(const formulation::Instance& instance, int extra_rows);

  int horizon() const { return horizon_; }
  int FirstExtraRow() const { return horizon_; }
  const qp::QpProblem& problem() const { return problem_; }
  qp::QpProblem& mutable_problem() { return problem_; }
  double constant() const { return constant_; }

  // s_const + α_j·u for 1 <= j <= H.
  double Position(int j, const Eigen::VectorXd& u) const;
  double PositionConstant() const { return s_const_; }

  // Sets row r to  lower <= α_j·u + ego_speed_coeff u(j) <= upper  (position bounds at step j
  // shifted by a multiple of u(j), the form of every (C3)/(C4) side); infinite bounds switch it off.
  void SetPositionRow(int r, int j, double ego_speed_coeff, double lower, double upper);
  void ClearRow(int r);
  // New bounds for a position row set by SetPositionRow (coefficients unchanged).
  void SetPositionRowBounds(int r, double lower, double upper) {
    problem_.row_lower(r) = lower - s_const_;
    problem_.row_upper(r) = upper - s_const_;
  }

 private:
  int horizon_;
  double dt_;
  double s_const_;
  double constant_;
  qp::QpProblem problem_;
};

}  // namespace overtake::solvers
