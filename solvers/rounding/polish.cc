#include <algorithm>
#include <limits>
#include <sstream>

#include "formulation/condensed_model.h"
#include "formulation/feasibility.h"
#include "solvers/qp/qp_problem.h"
#include "solvers/rounding/pipeline_steps.h"

namespace overtake::rounding {
namespace {

using formulation::Instance;
using formulation::kOncomingLane;
using formulation::SparseQp;

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

SparseQp BuildPolishQp(const Instance& instance, const std::vector<int>& lane, const Sides& sides) {
  const int horizon = instance.horizon;
  // The condensed model: objective in u, (C1) bounds, (C2) rows; plus γ2 Σ D(j) as constant.
  const formulation::CondensedModel model = formulation::BuildCondensedModel(instance);
  SparseQp qp = model.qp;
  for (int j = 1; j <= horizon; ++j) qp.constant += instance.weights.lane * lane[j - 1];
  // One row per active (p, j), with s(j) = s_const + α_j·u.
  const double s_const = model.position_constant;
  for (int p = 0; p < static_cast<int>(instance.vehicles.size()); ++p) {
    const auto& veh = instance.vehicles[p];
    const double f = veh.lane == kOncomingLane ? instance.EgoSpeedFactor() : 0.0;
    for (int j = 1; j <= horizon; ++j) {
      const signed char side = sides[p][j - 1];
      if (lane[j - 1] != veh.lane || side == 0) continue;
      const double c0 = instance.Clearance(p, j);
      const double gap = veh.s[j] - s_const;
      // ahead:  α_j·u - f u(j) >= c0 + gap;   behind: -α_j·u - f u(j) >= c0 - gap.
      std::vector<std::pair<int, double>> terms;
      model.AppendPositionTerms(j, side, &terms);
      terms.back().second -= f;
      qp.AddRow(terms, side > 0 ? c0 + gap : c0 - gap, kInf);
    }
  }
  return qp;
}

PolishResult Polish(const Instance& instance, const std::vector<int>& lane, const Sides& sides,
                    qp::ActiveSetSolver& solver) {
  PolishResult out;
  const SparseQp sparse = BuildPolishQp(instance, lane, sides);
  const qp::QpProblem problem = qp::FromSparse(sparse);
  const qp::QpResult& result = solver.Solve(problem);
  if (result.status != qp::QpStatus::kOptimal) {
    out.message = "polish QP " + std::string(qp::ToString(result.status)) + ": " + result.message;
    return out;
  }
  out.plan.u.assign(result.x.data(), result.x.data() + result.x.size());
  // Clamp roundoff outside (C1); the QP's own tolerance is far below the checker's.
  for (double& u : out.plan.u) u = std::clamp(u, 0.0, instance.limits.v_max);
  out.plan.lane = lane;
  const formulation::FeasibilityReport check = formulation::CheckFeasibility(instance, out.plan);
  if (!check.feasible) {
    out.message = "polish QP optimal but its plan fails the check: " + check.message;
    return out;
  }
  out.feasible = true;
  out.objective = formulation::Objective(instance, out.plan);
  return out;
}

std::string CandidateOrigin::Describe() const {
  std::ostringstream out;
  switch (step) {
    case CandidateStep::kRounding: out << "rounded relaxation" << (other_side_rule ? ", other side rule" : ""); break;
    case CandidateStep::kSweep:
    case CandidateStep::kR1:
      out << "threshold sweep (theta = " << threshold << ")" << (other_side_rule ? " other side rule" : "");
      break;
    case CandidateStep::kR2: out << "repair R2 (keep lane " << start_lane << ")"; break;
    case CandidateStep::kR3: out << "repair R3 (own lane from step " << return_step << ")"; break;
  }
  return out.str();
}

CandidatePool::CandidatePool(const PipelineContext& context) : context_(context), solver_(context.settings.polish) {}

bool CandidatePool::Try(const std::vector<int>& lane, const Sides& sides, const CandidateOrigin& origin) {
  ++polishes_;
  if (origin.IsRepair() && std::find(repairs_tried_.begin(), repairs_tried_.end(), origin.step) == repairs_tried_.end())
    repairs_tried_.push_back(origin.step);
  PolishResult polished = Polish(context_.instance, lane, sides, solver_);
  if (!polished.feasible) {
    last_failure_ = origin.Describe() + ": " + polished.message;
    return false;
  }
  if (has_plan_ && !(polished.objective < objective_)) return true;
  if (!has_plan_) first_plan_ms_ = context_.budget.deadline->ElapsedMs();
  has_plan_ = true;
  plan_ = std::move(polished.plan);
  objective_ = polished.objective;
  plan_origin_ = origin;
  return true;
}

}  // namespace overtake::rounding
