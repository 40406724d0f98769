// Settings of the dense active-set QP solver.
#pragma once

#include <string>

namespace overtake::qp {

struct QpSettings {
  // A constraint a'x >= b counts as violated when b - a'x > primal_tolerance * max(1, |b|) (units of the row).
  double primal_tolerance = 1e-9;
  // An inequality multiplier below -dual_tolerance is dropped from the working set (units of the objective per row unit).
  double dual_tolerance = 1e-10;
  // A new normal n is linearly dependent on the working set when |J2'n| <= dependence_tolerance * |J'n|
  // (J'n is n in the P-metric; J2 spans the null space of the active normals).
  double dependence_tolerance = 1e-10;
  // Cap on working-set changes (adds + drops) per Solve, summed over proximal iterations.
  int max_iterations = 2000;
  // P counts as positive definite when its Cholesky pivots satisfy min L_ii^2 >= pd_tolerance * max(1, max P_ii).
  double pd_tolerance = 1e-10;
  // Singular P: proximal weight rho = proximal_weight * max(1, max P_ii) of the outer iterations
  //   x_{k+1} = argmin 1/2 x'Px + q'x + rho/2 |x - x_k|^2  over the feasible set.
  double proximal_weight = 1e-4;
  // Proximal iterations stop when |x_{k+1} - x_k|_inf <= proximal_step_tolerance * max(1, |x_{k+1}|_inf).
  double proximal_step_tolerance = 1e-10;
  // Cap on proximal iterations per Solve.
  int max_proximal_iterations = 200;
  // Fill QpResult::primal_residual / dual_residual / objective (costs O(n^2 + m n) per Solve).
  bool compute_residuals = true;

  bool IsValid(std::string* why) const;
};

}  // namespace overtake::qp

namespace overtake::qp {

// Settings of the sparse active-set QP solver (sparse_active_set_solver.h): the dense solver's
// tolerances and limits, plus those of its regularized KKT factor.
struct SparseQpSettings {
  QpSettings base;  // tolerances and limits, meant as for the dense solver; dependence is tested as
                    // |n - N r|_2 <= dependence_tolerance |n|_2 (the part of n outside the working set's span)
  // δ of the regularized KKT matrix [P N; N' -δI], whose factor is that of M = P + N N'/δ (in units
  // of the rows squared per unit of P); iterative refinement removes its effect on the answer.
  double regularization = 1e-8;
  // Refinement stops when the residual of [P N; N' 0][a; b] = [f; g] is <= refinement_tolerance
  // times max(1, |f|_inf) in the first block and max(1, |g|_inf) in the second.
  double refinement_tolerance = 1e-13;
  // Cap on refinement steps (one solve with the factor each) per KKT solve and δ; past it δ is
  // divided by 100 for the rest of the QP solve (working_set_kkt.h).
  int max_refinement_steps = 10;
  // P is taken as positive definite on the null space of the equalities when every pivot of
  // P + E'E/δ is >= pd_pivot_tolerance * max(1, max P_ii); otherwise proximal iterations run.
  double pd_pivot_tolerance = 1e-7;

  bool IsValid(std::string* why) const;
};

}  // namespace overtake::qp
