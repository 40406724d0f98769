// What a relaxation engine returns to the rounding pipeline, and the engine seam itself:
// a function that solves the continuous relaxation of the big-M MIQP (a convex QP,
// formulation::SparseQp) before a deadline. Ipopt and NLopt implement it; the pipeline
// (relaxation_rounding.h) is shared.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "formulation/sparse_qp.h"
#include "solvers/deadline.h"

namespace overtake::rounding {

enum class RelaxationStatus {
  kOptimal,     // converged to the engine's optimality tolerance: the objective is a lower bound
  kInfeasible,  // the engine reports the relaxation infeasible (a hint, not a certificate)
  kLimit,       // an iteration or evaluation limit stopped it; x is the last iterate
  kTimeLimit,   // the wall-time limit stopped it
  kFailure,     // exception, NaN, divergence, or a failure code; see message
};
std::string_view ToString(RelaxationStatus status);

struct RelaxationResult {
  RelaxationStatus status = RelaxationStatus::kFailure;
  std::string message = "relaxation was not solved";
  std::vector<double> x;            // last iterate (empty when the engine produced none)
  double objective = 0.0;           // SparseQp::Objective(x), constant included, when x is set
  // Multipliers with P x + q + A'y + w = 0 (Ipopt's signs), when the engine provides them;
  // they turn the objective into a rigorous weak-duality bound (qp::DualBound, solvers/qp/dual_bound.h).
  std::vector<double> row_duals, bound_duals;
  int iterations = 0;               // engine iterations (Ipopt) or function evaluations (NLopt)
};

// The wall-time budget of one solve: the deadline and the limit it was made with.
struct TimeBudget {
  const solvers::Deadline* deadline = nullptr;
  double limit_ms = 0.0;  // total limit of the solve, ms (may be infinite)

  bool Expired() const { return deadline->Expired(); }
  // Wall time left, ms (infinite when the limit is), never negative.
  double RemainingMs() const;
};

// Solves `qp` (convex) within `budget`; must not throw.
using RelaxationEngine = std::function<RelaxationResult(const formulation::SparseQp& qp, const TimeBudget& budget)>;

}  // namespace overtake::rounding
