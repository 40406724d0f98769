// Sparse convex QP solver for SparseQpProblem: the dual active-set method of
// active_set_solver.h (same statuses, warm starts, proximal iterations for a singular P, same
// QpResult) with its linear algebra on a CHOLMOD factor that follows the working set by rank-one
// updates and downdates (sparse_dual_active_set.h, working_set_kkt.h). Made for banded problems
// such as formulation/state_model.h, where every operation is O(n) instead of the dense O(n^2).
//
//   SparseActiveSetSolver solver(settings);
//   const QpResult& root = solver.Solve(problem);
//   const QpResult& child = solver.Solve(child_problem, &root_ws);   // a copy of root.working_set
//
// P may be singular where equalities fix the variables (the state model's positions carry no
// cost but the dynamics fix them): what must be definite is P on the null space of the equality
// rows, judged from the pivots of P + E'E/δ and cached while P and the equality rows stay the
// same. Otherwise (an LP) the proximal iterations x_{k+1} = argmin f(x) + rho/2 |x - x_k|_D^2 of the
// dense solver run (D = diag(proximal_weights)), each a dual solve with P + rho D warm-started from
// the last; P + rho D must then be definite on the equalities' null space.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "solvers/qp/qp_result.h"
#include "solvers/qp/qp_settings.h"
#include "solvers/qp/sparse_constraint_set.h"
#include "solvers/qp/sparse_dual_active_set.h"
#include "solvers/qp/sparse_qp_problem.h"
#include "solvers/qp/working_set_kkt.h"

namespace overtake::qp {

class SparseActiveSetSolver {
 public:
  explicit SparseActiveSetSolver(SparseQpSettings settings = {});

  const QpResult& Solve(const SparseQpProblem& problem, const WorkingSet* warm_start = nullptr,
                        const Eigen::VectorXd* primal_guess = nullptr);

  const SparseQpSettings& settings() const { return settings_; }
  const QpResult& result() const { return result_; }
  double proximal_weight() const { return rho_; }
  // The KKT factor's counters (refinement steps, factorizations, updates/downdates) since construction.
  const WorkingSetKkt& kkt() const { return kkt_; }

 private:
  // Sets rho_ (0 when P is definite on the equalities' null space); false if no rho helps.
  bool DecideDefiniteness(const SparseQpProblem& problem);
  DualStatus SolveProximal(const SparseQpProblem& problem, const Eigen::VectorXd* primal_guess, int* iterations);
  bool IsRecessionDirection(const SparseQpProblem& problem, const Eigen::VectorXd& d);
  void Finish(const SparseQpProblem& problem, QpStatus status, const char* message);

  SparseQpSettings settings_;
  QpResult result_;
  SparseConstraintSet constraints_;
  WorkingSetKkt kkt_;
  SparseDualActiveSet dual_;
  double rho_ = 0.0;
  bool unbounded_ = false, proximal_limit_ = false;
  // Key of the definiteness decision: P's entries, then per equality its index and terms.
  std::vector<double> definiteness_key_, key_;
  std::vector<ConstraintRef> warm_, equalities_;
  Eigen::VectorXd linear_, center_, step_, gradient_;
};

}  // namespace overtake::qp
