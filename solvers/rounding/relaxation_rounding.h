// The relaxation-rounding pipeline shared by `ipopt-round` and `nlopt-round`:
//
//   1. relaxation: the continuous relaxation of the big-M MIQP (formulation/big_m.h),
//      solved by a RelaxationEngine (Ipopt or NLopt);
//   2. rounding:   D(j) = [D_relaxed(j) >= threshold]; for every vehicle p in the ego's
//      lane at step j the side of the disjunction |ŝp(j) - s(j)| >= c is the sign of the
//      relaxed gap s_relaxed(j) - ŝp(j) (ahead when positive), except where the reachable
//      set rules one side out;
//   3. polish:     the QP in u alone with D and the sides fixed (C1, C2 and one half-plane
//      per active (p, j)), solved by the project's active-set QP (overtake::qp);
//   4. repair, when the polish is infeasible, in order:
//        R1 sweep:      every threshold θ among the relaxed D values (> sweep_floor):
//                       the best feasible polish of D_θ(j) = [D_relaxed(j) >= θ];
//        R2 keep lane:  D(j) = l0 for all j, sides as at step 0 (no vehicle in the ego's
//                       lane can be passed without leaving it);
//        R3 return:     D = rounded D up to step t-1, own lane from step t on, for
//                       t = 1, 2, ..., H: the first t whose polish is feasible.
//   The first feasible polish is the plan (status `feasible`); none gives `no_solution`
//   (or `time_limit` / `error` when the relaxation was stopped by a limit / failed).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "formulation/big_m.h"
#include "formulation/instance.h"
#include "formulation/plan.h"
#include "formulation/reachable_set.h"
#include "formulation/sparse_qp.h"
#include "solvers/qp/active_set_solver.h"
#include "solvers/rounding/pipeline_settings.h"
#include "solvers/rounding/relaxation.h"
#include "solvers/solution.h"

namespace overtake::rounding {

// sides[p][j-1] = +1 when the ego is to be ahead of vehicle p at step j, -1 behind,
// 0 when p's lane is not the ego's lane at j (the disjunction is inactive there).
using Sides = std::vector<std::vector<signed char>>;

// Sides for `lane` from the relaxed speeds (H values): sign of s_relaxed(j) - ŝp(j), with
// a side forced where the reachable set makes the other one impossible.
Sides RoundSides(const formulation::Instance& instance, const formulation::ReachableSet& reachable,
                 const std::vector<int>& lane, const std::vector<double>& relaxed_u, bool consistent);

// The QP in u(1..H) with D = lane and the given sides: objective Σ -γ1 u + γ3 (Δu)² (+ γ2 ΣD
// as constant), (C1) as bounds, (C2) rows, and for every active (p, j) one row
//   behind: ŝp(j) - s(j) >= c,   ahead: s(j) - ŝp(j) >= c,   c = Lp + mp(j) [+ (Ml/v̄) u(j)].
formulation::SparseQp BuildPolishQp(const formulation::Instance& instance, const std::vector<int>& lane,
                                    const Sides& sides);

struct PolishResult {
  bool feasible = false;    // the QP solved and its plan passes CheckFeasibility
  formulation::Plan plan;
  double objective = 0.0;   // formulation::Objective of plan
  std::string message;      // why not, when not feasible
};

// Solves BuildPolishQp with `solver` (its Hessian cache makes repeated polishes of one
// instance cheap) and checks the plan on (C1)-(C4).
PolishResult Polish(const formulation::Instance& instance, const std::vector<int>& lane, const Sides& sides,
                    qp::ActiveSetSolver& solver);

// Weak-duality lower bound on the minimum of the convex `qp` from the multipliers in
// `relaxation` (any multipliers give a valid bound; optimal ones give the optimum):
//   min_x  f(x) + Σ_i y_i (a_i'x - bound_i(y_i)) + Σ_{j quadratic} w_j (x_j - bound_j(w_j))
// over x_j in [lower_j, upper_j] for the variables without a Hessian entry and over all
// of R for the others (closed forms). Empty when there are no multipliers, the Hessian
// block is not positive definite, or the bound is -inf.
std::optional<double> DualBound(const formulation::SparseQp& qp, const RelaxationResult& relaxation);

// The whole pipeline on a validated instance. The result has status, message, plan,
// objective, bound (the relaxation optimum, only when the engine reported optimality),
// nodes (relaxation + polish QPs) and exact = false.
solvers::Solution RunRoundingPipeline(const formulation::Instance& instance, const RelaxationEngine& engine,
                                      const PipelineSettings& settings, const TimeBudget& budget);

}  // namespace overtake::rounding
