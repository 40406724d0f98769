// The steps of the relaxation-rounding pipeline (relaxation_rounding.h runs them in order):
//
//   Relax          the continuous relaxation of the big-M MIQP by the engine, and its bound;
//   RoundLanes     D_θ(j) = [D_relaxed(j) >= θ];
//   SidesFor       the ahead/behind side of every active disjunction (RoundSides, or the
//                  relaxed side binaries);
//   Polish         the QP in u alone with D and the sides fixed (BuildPolishQp), checked on
//                  (C1)-(C4); CandidatePool keeps the best polished plan and where it came from;
//   PolishRounding the rounding at `threshold` (and, with threshold_sweep = always, the other
//                  side rule and the sweep);
//   Sweep          the threshold sweep: D_θ for every distinct relaxed D value θ > sweep_floor;
//   Repair         R1 the sweep (threshold_sweep = repair), R2 keep lane, R3 own lane from step t.
//
// Every step after Relax reads one PipelineContext and adds candidates to one CandidatePool.
#pragma once

#include <cmath>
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

namespace overtake::rounding {

// --- Relax -------------------------------------------------------------------------------

// The relaxation's outcome as the later steps read it.
struct RelaxedPoint {
  RelaxationResult result;      // what the engine returned
  bool usable = false;          // x has one finite value per variable of the encoding
  std::optional<double> bound;  // lower bound on the MIQP's minimum, only when the engine converged
  std::vector<double> u;        // relaxed u(1..H) (index j-1); v0 clamped to [0, v̄] when not usable
  std::string note;             // "relaxation <status> (<engine message>)", for the solution's message
};

// Solves encoding.qp with `engine`. The bound is DualBound of the engine's multipliers, else
// the relaxation's objective, and only after convergence to a usable point.
RelaxedPoint Relax(const formulation::Instance& instance, const formulation::BigMEncoding& encoding,
                   const RelaxationEngine& engine, const TimeBudget& budget);

// What every step after Relax reads.
struct PipelineContext {
  const formulation::Instance& instance;
  const formulation::ReachableSet& reachable;
  const formulation::BigMEncoding& encoding;
  const RelaxedPoint& relaxed;
  const PipelineSettings& settings;
  const TimeBudget& budget;
};

// --- Round -------------------------------------------------------------------------------

// D_θ(j) = [D_relaxed(j) >= θ] (index j-1); D(j) = l0 at every step when the point is not usable.
std::vector<int> RoundLanes(const PipelineContext& context, double theta);

// sides[p][j-1] = +1 when the ego is to be ahead of vehicle p at step j, -1 behind,
// 0 when p's lane is not the ego's lane at j (the disjunction is inactive there).
using Sides = std::vector<std::vector<signed char>>;

// Sides for `lane` from the relaxed speeds (H values): sign of s_relaxed(j) - ŝp(j), with
// a side forced where the reachable set makes the other one impossible; with `consistent`
// one side per maximal run of steps in p's lane (the run's first step decides, the step-0
// side when the run starts at step 1 in the ego's initial lane).
Sides RoundSides(const formulation::Instance& instance, const formulation::ReachableSet& reachable,
                 const std::vector<int>& lane, const std::vector<double>& relaxed_u, bool consistent);

// The pipeline's side rule for `lane`: RoundSides from the relaxed u, then, with
// sides_from_binaries, the relaxed side binary z >= 0.5 wherever a side is active.
Sides SidesFor(const PipelineContext& context, const std::vector<int>& lane, bool consistent);

// --- Polish ------------------------------------------------------------------------------

// The QP in u(1..H) with D = lane and the given sides: the condensed model (objective
// Σ -γ1 u + γ3 (Δu)², (C1) bounds, (C2) rows; formulation/condensed_model.h) with γ2 ΣD as
// constant, and for every active (p, j) one row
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

// The step that produced a candidate (lane, sides).
enum class CandidateStep {
  kRounding,  // D at `threshold`
  kSweep,     // the always-on threshold sweep
  kR1,        // repair R1: the threshold sweep as a repair
  kR2,        // repair R2: keep the current lane
  kR3,        // repair R3: the rounded lanes up to step t-1, the own lane from t on
};

// Where a candidate came from.
struct CandidateOrigin {
  CandidateStep step = CandidateStep::kRounding;
  double threshold = NAN;         // θ of the lanes D_θ (kRounding, kSweep, kR1; for kR3 of the prefix)
  bool consistent_sides = true;   // the side rule of the candidate's sides
  bool other_side_rule = false;   // the rule other than PipelineSettings::consistent_sides
  int return_step = 0;            // kR3: t
  int start_lane = 0;             // kR2: the lane kept (l0)

  bool IsRepair() const { return step == CandidateStep::kR1 || step == CandidateStep::kR2 || step == CandidateStep::kR3; }
  // As the solution's message names it: "rounded relaxation", "threshold sweep (theta = 0.41)",
  // "repair R2 (keep lane 0)", "repair R3 (own lane from step 3)", with ", other side rule".
  std::string Describe() const;
};

// The polished candidates of one solve: the best feasible plan, where it came from, and
// what was tried.
class CandidatePool {
 public:
  CandidatePool(const PipelineContext& context);

  // Polishes (lane, sides); keeps the plan when it is feasible and better than the one held.
  // Returns whether the polish was feasible (better or not).
  bool Try(const std::vector<int>& lane, const Sides& sides, const CandidateOrigin& origin);

  bool has_plan() const { return has_plan_; }
  const formulation::Plan& plan() const { return plan_; }
  double objective() const { return objective_; }
  const CandidateOrigin& plan_origin() const { return plan_origin_; }
  int polishes() const { return polishes_; }
  // Time from the solve's start to the first feasible polish, ms (when has_plan()).
  double first_plan_ms() const { return first_plan_ms_; }
  // The repair steps that polished at least one candidate, in order (kR1, kR2, kR3).
  const std::vector<CandidateStep>& repairs_tried() const { return repairs_tried_; }
  // "<origin>: <why>" of the last infeasible polish, empty when none failed.
  const std::string& last_failure() const { return last_failure_; }

 private:
  const PipelineContext& context_;
  qp::ActiveSetSolver solver_;
  bool has_plan_ = false;
  formulation::Plan plan_;
  double objective_ = 0.0;
  CandidateOrigin plan_origin_;
  int polishes_ = 0;
  double first_plan_ms_ = 0.0;
  std::vector<CandidateStep> repairs_tried_;
  std::string last_failure_;
};

// --- The candidate-producing steps -----------------------------------------------------

// The rounding at settings.threshold with the configured side rule; with threshold_sweep =
// always also with the other side rule, then the Sweep. Needs a usable relaxed point.
void PolishRounding(const PipelineContext& context, const std::vector<int>& rounded, CandidatePool* pool);

// The threshold sweep (`step` kSweep or kR1): D_θ for every distinct relaxed D value
// θ > sweep_floor (θ capped at 1), lanes already tried skipped, each polished with the
// configured side rule and, with threshold_sweep = always, also the other. Stops when the
// budget expires. Needs a usable relaxed point.
void Sweep(const PipelineContext& context, const std::vector<int>& rounded, CandidateStep step, CandidatePool* pool);

// The repairs, in order, until one gives a plan: R1 (when the point is usable and
// threshold_sweep = repair), R2 D = l0 at every step, R3 for t = 1, 2, ..., H the rounded
// lanes with the own lane from step t on (lanes R2 or the rounding already tried skipped).
void Repair(const PipelineContext& context, const std::vector<int>& rounded, CandidatePool* pool);

}  // namespace overtake::rounding
