// The condensed model of formulation/condensed_model.h (the MI-MPC's continuous part in the
// speeds u(1..H) alone) as a dense, mutable QP for the exact backends' node relaxations:
//
//   minimize 1/2 u'Pu + q'u + constant   s.t. (C1) bounds, (C2) rows 0..H-1, and
//   `extra_rows` rows after them, each switched off (±infinity) until SetPositionRow sets it.
//
// For fixed lanes and disjunction sides, every (C3)/(C4) constraint is one more row
// α_j·u ± f e_j·u ⋛ bound, so the whole per-sequence problem is this QP plus rows.
// The lane cost γ2 Σ D(j) is constant for fixed D and is not part of it.
#pragma once

#include <Eigen/Core>

#include "formulation/condensed_model.h"
#include "formulation/instance.h"
#include "solvers/qp/qp_problem.h"

namespace overtake::solvers {

class CondensedQp {
 public:
  // `extra_rows` rows after the H rate rows are reserved, all inactive (±infinity).
  CondensedQp(const formulation::Instance& instance, int extra_rows);

  int horizon() const { return model_.horizon; }
  int FirstExtraRow() const { return model_.horizon; }
  const qp::QpProblem& problem() const { return problem_; }
  qp::QpProblem& mutable_problem() { return problem_; }
  double constant() const { return model_.qp.constant; }

  // s_const + α_j·u for 1 <= j <= H.
  double Position(int j, const Eigen::VectorXd& u) const { return model_.Position(j, u); }
  double PositionConstant() const { return model_.position_constant; }

  // Sets row r to  lower <= α_j·u + ego_speed_coeff u(j) <= upper  (position bounds at step j
  // shifted by a multiple of u(j), the form of every (C3)/(C4) side); infinite bounds switch it off.
  void SetPositionRow(int r, int j, double ego_speed_coeff, double lower, double upper);
  void ClearRow(int r);
  // New bounds for a position row set by SetPositionRow (coefficients unchanged).
  void SetPositionRowBounds(int r, double lower, double upper) {
    problem_.row_lower(r) = lower - model_.position_constant;
    problem_.row_upper(r) = upper - model_.position_constant;
  }

 private:
  formulation::CondensedModel model_;
  qp::QpProblem problem_;
};

}  // namespace overtake::solvers
