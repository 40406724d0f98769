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
