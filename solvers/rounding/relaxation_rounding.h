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
// Each step is a function of pipeline_steps.h; this runs them in order.
#pragma once

#include "formulation/instance.h"
#include "solvers/rounding/pipeline_settings.h"
#include "solvers/rounding/relaxation.h"
#include "solvers/solution.h"

namespace overtake::rounding {

// The whole pipeline on a validated instance. The result has status, message, plan,
// objective, bound (the relaxation optimum, only when the engine reported optimality),
// nodes (relaxation + polish QPs) and exact = false.
solvers::Solution RunRoundingPipeline(const formulation::Instance& instance, const RelaxationEngine& engine,
                                      const PipelineSettings& settings, const TimeBudget& budget);

}  // namespace overtake::rounding
