// A weak-duality lower bound on the minimum of a convex QP from any multipliers (e.g. an NLP
// solver's), so that a relaxation's value is rigorous even when its primal point is slightly off.
//
// For the SparseQp  min 1/2 x'Px + q'x + c  s.t. row_lower <= Ax <= row_upper, lower <= x <= upper,
// and multipliers y (rows) and w (bounds) with Ipopt's signs (P x + q + A'y + w = 0 at an
// optimum; y_i > 0 multiplies a_i'x - row_upper_i <= 0, y_i < 0 multiplies a_i'x - row_lower_i >= 0,
// likewise w_j), the Lagrangian
//   L(x) = 1/2 x'Px + q'x + c + Σ_i y_i (a_i'x - bound_i(y_i)) + Σ_{j quadratic} w_j (x_j - bound_j(w_j))
// is, for every feasible x, at most the objective. Its minimum over x_j in [lower_j, upper_j]
// for the variables without a Hessian entry (linear: closed form per variable) and over all of
// R^k for the k variables with one (1/2 x'Px + r'x: -1/2 r'P⁻¹r by Cholesky) is a lower bound
// on the QP's minimum; with optimal multipliers it is the minimum. A multiplier on an infinite
// bound is clipped to 0.
#pragma once

#include <optional>
#include <vector>

#include "formulation/sparse_qp.h"

namespace overtake::qp {

// Empty when the multipliers have the wrong sizes or are not finite, the Hessian block is not
// positive definite, or the bound is -inf.
std::optional<double> DualBound(const formulation::SparseQp& qp, const std::vector<double>& row_duals,
                                const std::vector<double>& bound_duals);

}  // namespace overtake::qp
