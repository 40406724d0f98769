// Dense convex QP solver (Goldfarb-Idnani dual active set) for QpProblem.
//
//   ActiveSetSolver solver(settings);
//   const QpResult& root = solver.Solve(problem);                     // cold
//   const QpResult& child = solver.Solve(child_problem, &root_ws);    // warm: a copy of root.working_set
//
// Hessian cache: Solve factorizes P (Cholesky, O(n^3)) only when P differs bitwise from the P
// of the previous factorization (an O(n^2) comparison), so a caller that changes only q and the
// bounds/rows between calls (branch-and-bound) pays the factorization once.
//
// Positive definite P: one dual active-set solve, exact. Singular P (P = 0 is an LP): proximal
// point iterations  x_{k+1} = argmin f(x) + rho/2 |x - x_k|^2  on the same feasible set, each
// one the dual method with Hessian P + rho I warm-started from the previous working set; they stop
// when x stops moving, at an exact solution of the original problem (finitely for an LP).
//
// Warm start changes the work, never the answer: a working set (e.g. the parent node's) or a
// primal guess (the constraints active there) only seeds the dual method, which restores dual
// feasibility first. Entries of the wrong size, or on infinite bounds, are ignored.
// The result lives in the solver and is overwritten by the next Solve. After the first call at a
// given size, Solve does not allocate (with compute_residuals and messages of bounded length).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "solvers/qp/constraint_set.h"
#include "solvers/qp/dual_active_set.h"
#include "solvers/qp/qp_problem.h"
#include "solvers/qp/qp_result.h"
#include "solvers/qp/qp_settings.h"

namespace overtake::qp {

class ActiveSetSolver {
 public:
  explicit ActiveSetSolver(QpSettings settings = {});

  const QpResult& Solve(const QpProblem& problem, const WorkingSet* warm_start = nullptr,
                        const Eigen::VectorXd* primal_guess = nullptr);

  const QpSettings& settings() const { return settings_; }
  const QpResult& result() const { return result_; }
  // Forgets the cached factorization (the next Solve factorizes P again).
  void InvalidateHessian() { hessian_valid_ = false; }
  // Proximal weight in use (0 when the cached P is positive definite).
  double proximal_weight() const { return rho_; }

 private:
  // Cholesky of P (or P + rho I when P is singular) and J0 = L^{-T}; false if P is not PSD.
  bool FactorizeIfChanged(const Eigen::MatrixXd& P);
  DualStatus SolveProximal(const QpProblem& problem, const Eigen::VectorXd* primal_guess, int* iterations);
  // Certificate of unboundedness for a proximal step d: P d = 0, q'd < 0, d in the recession cone.
  bool IsRecessionDirection(const QpProblem& problem, const Eigen::VectorXd& d);
  void Finish(const QpProblem& problem, QpStatus status, const char* message);

  QpSettings settings_;
  QpResult result_;
  bool hessian_valid_ = false;
  std::uint64_t j0_stamp_ = 0;  // incremented by every factorization: identifies J0_
  double rho_ = 0.0;
  bool unbounded_ = false;       // last Solve found a recession direction
  bool proximal_limit_ = false;  // last Solve ran out of proximal iterations
  Eigen::MatrixXd factorized_P_;  // the P of J0_
  Eigen::MatrixXd J0_;
  Eigen::LLT<Eigen::MatrixXd> cholesky_;
  ConstraintSet constraints_;
  DualActiveSet dual_;
  std::vector<ConstraintRef> warm_;
  Eigen::VectorXd linear_, center_, step_, gradient_;
};

}  // namespace overtake::qp
