// The relaxation engine of `nlopt-round`: a formulation::SparseQp solved with NLopt's SLSQP
// (nlopt::LD_SLSQP through the C++ API). Every finite row bound is one inequality c(x) <= 0
//   upper: a'x - row_upper <= 0,   lower: row_lower - a'x <= 0   (vector-valued, one call),
// variable bounds go to set_lower/upper_bounds, and f(x) = 1/2 x'Px + q'x + c with
// gradient Px + q. NLopt errors (exceptions, failure codes, NaN) become RelaxationStatus
// values with a message; nothing throws out of the engine.
#pragma once

#include <string>
#include <vector>

#include "formulation/sparse_qp.h"
#include "solvers/rounding/relaxation.h"

namespace overtake::rounding {

struct NloptRelaxationSettings {
  double ftol_rel = 1e-10;              // stop when |Δf| <= ftol_rel |f| between iterations (NLopt ftol_rel)
  double xtol_rel = 1e-8;               // stop when |Δx_i| <= xtol_rel |x_i| (NLopt xtol_rel)
  double constraint_tolerance = 1e-8;   // tolerance of every inequality c(x) <= 0, in row units
  int max_evaluations = 1000;           // cap on objective evaluations (NLopt maxeval), >= 1
  double max_time_s = 60.0;             // wall-time cap of one relaxation, s (the solve's budget also applies)
  int print_level = 0;                  // 0 silent, 1 one line per relaxation on stderr, 2 also every evaluation
  // A converged point counts as optimal only if it violates no row or bound by more than this (row units).
  double feasibility_tolerance = 1e-6;
  bool IsValid(std::string* why) const;
};

// Solves `qp` from x0 (the midpoint of finite bounds, clamped) within the budget.
RelaxationResult SolveWithNlopt(const formulation::SparseQp& qp, const NloptRelaxationSettings& settings,
                                const TimeBudget& budget);

RelaxationEngine MakeNloptEngine(const NloptRelaxationSettings& settings);

}  // namespace overtake::rounding
