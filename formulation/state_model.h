// The continuous part of the MI-MPC in the states (s(j), u(j)) of every step, with the
// dynamics kept as equality rows: the "sparse" twin of condensed_model.h, for long horizons,
// where the condensed position rows α_j·u (j nonzeros each) make every dense operation O(H^2).
//
//   variables  x = (s(1), u(1), s(2), u(2), ..., s(H), u(H)):  s(j) is column 2(j-1), u(j) 2(j-1)+1;
//   minimize   the condensed objective on the u columns (P = 2γ3 L'L, q = -γ1·1 - 2γ3 v0 e1, the same
//              constant γ3 v0²); the s columns carry no cost;
//   rows 0..H-1, the dynamics (trapezoid rule), equalities:
//              s(j) - s(j-1) - Ts/2 (u(j) + u(j-1)) = 0,  with s(0) = s0, u(0) = v0 folded into row 0:
//              s(1) - Ts/2 u(1) = s0 + Ts/2 v0;
//   rows H..2H-1, (C2):  A_min Ts <= u(j) - u(j-1) <= A_max Ts  (u(0) = v0 folded into row H);
//   bounds     (C1) 0 <= u(j) <= v̄, s(j) free.
// Eliminating s with the dynamics gives s(j) = s_const + α_j·u: exactly the condensed QP. Every
// row and the Hessian couple only the columns of steps j-1 and j, so with this interleaved order
// P + Σ a a' over any set of these rows, bounds and the (C3)/(C4) rows s(j) ± f u(j) has
// bandwidth 3: its Cholesky factor has no fill outside the band (O(H) to factorize and solve).
#pragma once

#include "formulation/instance.h"
#include "formulation/sparse_qp.h"

namespace overtake::formulation {

struct StateModel {
  int horizon = 0;
  SparseQp qp;  // 2H columns; rows 0..H-1 dynamics, H..2H-1 (C2)

  static int PositionColumn(int j) { return 2 * (j - 1); }  // s(j), 1 <= j <= H
  static int SpeedColumn(int j) { return 2 * (j - 1) + 1; }  // u(j), 1 <= j <= H
  int FirstRateRow() const { return horizon; }
};

// Built from BuildCondensedModel's objective and (C1)/(C2), so that the two models cannot drift apart.
StateModel BuildStateModel(const Instance& instance);

}  // namespace overtake::formulation
