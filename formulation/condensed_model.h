// The continuous part of the MI-MPC in the speeds u(1..H) alone ("condensed": the positions
// are eliminated through the trapezoid rule), built once for every solver of the project:
// the exact backends' node QP (solvers/condensed/condensed_qp.h), the rounding polish and the
// big-M encoding (big_m.h) all start from it and add their own (C3)/(C4) rows.
//
//   minimize  Σ_j -γ1 u(j) + γ3 (u(j) - u(j-1))²  =  1/2 u'Pu + q'u + constant,
//             P = 2γ3 L'L (L lower bidiagonal: 1 on the diagonal, -1 below), tridiagonal,
//             q = -γ1·1 - 2γ3 v0 e1,  constant = γ3 v0²  (u(0) = v0 is data);
//   (C1)      0 <= u(j) <= v̄                                   variable bounds;
//   (C2)      A_min Ts <= u(j) - u(j-1) <= A_max Ts             row j-1, u(0) = v0 folded
//                                                              into the bounds of row 0;
//   s(j) = s_const + α_j·u,  s_const = s0 + Ts v0 / 2,  α_ji = Ts (i < j), Ts/2 (i = j), 0 (i > j).
//
// The lane cost γ2 Σ D(j) is not part of it (constant once D is fixed). The feasibility
// checker (feasibility.h) does not use this model: it is the referee and computes s(j) by
// the recursion of plan.h on its own.
#pragma once

#include <utility>
#include <vector>

#include "formulation/instance.h"
#include "formulation/sparse_qp.h"

namespace overtake::formulation {

struct CondensedModel {
  int horizon = 0;
  double dt = 0.0;
  // Variables u(1..H) as columns 0..H-1; P's upper triangle in `hessian` (per step j: the
  // diagonal 2γ3 of u(j), then for j > 1 the diagonal 2γ3 of u(j-1) and the -2γ3 coupling);
  // rows 0..H-1 are (C2).
  SparseQp qp;
  double position_constant = 0.0;  // s_const = s0 + Ts v0 / 2

  // α_ji, 1 <= i, j <= H.
  double PositionCoefficient(int j, int i) const { return i < j ? dt : i == j ? dt / 2.0 : 0.0; }
  // s(j) = s_const + α_j·u for 1 <= j <= H (u holds u(1..H) at 0..H-1).
  template <class Vector>
  double Position(int j, const Vector& u) const {
    double s = position_constant + dt / 2.0 * u[j - 1];
    for (int i = 0; i < j - 1; ++i) s += dt * u[i];
    return s;
  }
  // Appends (column of u(i), scale α_ji) for i = 1..j: the terms of scale·(s(j) - s_const).
  void AppendPositionTerms(int j, double scale, std::vector<std::pair<int, double>>* terms) const;
};

CondensedModel BuildCondensedModel(const Instance& instance);

}  // namespace overtake::formulation
