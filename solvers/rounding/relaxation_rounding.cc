#include "solvers/rounding/relaxation_rounding.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "formulation/condensed_model.h"
#include "formulation/feasibility.h"
#include "solvers/qp/active_set_solver.h"
#include "solvers/qp/qp_problem.h"

namespace overtake::rounding {
namespace {

using formulation::Instance;
using formulation::kOncomingLane;
using formulation::kOwnLane;
using formulation::SparseQp;

constexpr double kInf = std::numeric_limits<double>::infinity();

bool AllFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
}

// Replaces the per-step sides of every maximal run of steps in p's lane by one side: the
// step-0 side when the run starts at step 1 in the ego's initial lane, else the run's first.
void MakeRunsConsistent(const Instance& instance, const std::vector<int>& lane, Sides& sides) {
  const int horizon = instance.horizon;
  for (int p = 0; p < static_cast<int>(instance.vehicles.size()); ++p) {
    const auto& veh = instance.vehicles[p];
    const signed char initial = instance.ego.s > veh.s[0] ? 1 : -1;
    signed char run_side = 0;
    for (int j = 1; j <= horizon; ++j) {
      if (lane[j - 1] != veh.lane) {
        run_side = 0;
        continue;
      }
      if (run_side == 0) run_side = (j == 1 && instance.ego.lane == veh.lane) ? initial : sides[p][j - 1];
      sides[p][j - 1] = run_side;
    }
  }
}

// Status of the Solution when no plan was found, from what happened to the relaxation.
solvers::Status NoPlanStatus(RelaxationStatus relaxation, bool time_expired) {
  if (time_expired) return solvers::Status::kTimeLimit;
  switch (relaxation) {
    case RelaxationStatus::kLimit:
    case RelaxationStatus::kTimeLimit: return solvers::Status::kTimeLimit;
    case RelaxationStatus::kFailure: return solvers::Status::kError;
    case RelaxationStatus::kOptimal:
    case RelaxationStatus::kInfeasible: return solvers::Status::kNoSolution;
  }
  return solvers::Status::kNoSolution;
}

}  // namespace

Sides RoundSides(const Instance& instance, const formulation::ReachableSet& reachable, const std::vector<int>& lane,
                 const std::vector<double>& relaxed_u, bool consistent) {
  const int horizon = instance.horizon;
  const std::vector<double> s = formulation::EgoPositions(instance, relaxed_u);
  const bool have_reach = !reachable.empty && static_cast<int>(reachable.s_min.size()) == horizon + 1;
  Sides sides(instance.vehicles.size(), std::vector<signed char>(horizon, 0));
  for (int p = 0; p < static_cast<int>(instance.vehicles.size()); ++p) {
    const auto& veh = instance.vehicles[p];
    const double f = veh.lane == kOncomingLane ? instance.EgoSpeedFactor() : 0.0;
    for (int j = 1; j <= horizon; ++j) {
      if (lane[j - 1] != veh.lane) continue;
      signed char side = s[j] > veh.s[j] ? 1 : -1;
      if (have_reach) {
        const double c0 = instance.Clearance(p, j);
        // behind needs ŝ - s - c0 - f u >= 0: at best at the slowest profile;
        // ahead needs s - f u >= ŝ + c0: at most s_max - f v_min.
        const bool behind_possible = veh.s[j] - reachable.s_min[j] - c0 - f * reachable.v_min[j] >= 0.0;
        const bool ahead_possible = reachable.s_max[j] - f * reachable.v_min[j] - veh.s[j] - c0 >= 0.0;
        if (side > 0 && !ahead_possible && behind_possible) side = -1;
        if (side < 0 && !behind_possible && ahead_possible) side = 1;
      }
      sides[p][j - 1] = side;
    }
  }
  if (consistent) MakeRunsConsistent(instance, lane, sides);
  return sides;
}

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

std::optional<double> DualBound(const SparseQp& qp, const RelaxationResult& relaxation) {
  const int n = qp.num_variables;
  const int m = qp.num_rows;
  if (static_cast<int>(relaxation.row_duals.size()) != m || static_cast<int>(relaxation.bound_duals.size()) != n ||
      !AllFinite(relaxation.row_duals) || !AllFinite(relaxation.bound_duals))
    return std::nullopt;
  // L(x) = 1/2 x'Px + r'x + constant, r = q + A'y (+ w on the quadratic variables).
  double constant = qp.constant;
  Eigen::VectorXd r = Eigen::Map<const Eigen::VectorXd>(qp.linear.data(), n);
  for (int i = 0; i < m; ++i) {
    double y = relaxation.row_duals[i];
    // y > 0 multiplies a'x - upper <= 0, y < 0 multiplies a'x - lower >= 0; clip to a finite side.
    if (y > 0.0 && !std::isfinite(qp.row_upper[i])) y = 0.0;
    if (y < 0.0 && !std::isfinite(qp.row_lower[i])) y = 0.0;
    if (y == 0.0) continue;
    constant -= y * (y > 0.0 ? qp.row_upper[i] : qp.row_lower[i]);
    for (const auto& e : qp.rows)
      if (e.row == i) r(e.col) += y * e.value;
  }
  std::vector<int> position(n, -1);  // index among the quadratic variables
  std::vector<int> quadratic;
  for (const auto& e : qp.hessian)
    for (int c : {e.row, e.col})
      if (position[c] < 0 && e.value != 0.0) {
        position[c] = static_cast<int>(quadratic.size());
        quadratic.push_back(c);
      }
  double bound = constant;
  for (int j = 0; j < n; ++j) {
    if (position[j] >= 0) {
      double w = relaxation.bound_duals[j];
      if (w > 0.0 && !std::isfinite(qp.upper[j])) w = 0.0;
      if (w < 0.0 && !std::isfinite(qp.lower[j])) w = 0.0;
      r(j) += w;
      if (w != 0.0) bound -= w * (w > 0.0 ? qp.upper[j] : qp.lower[j]);
      continue;
    }
    // Linear variable: min of r_j x_j over [lower_j, upper_j].
    if (r(j) > 0.0) bound += std::isfinite(qp.lower[j]) ? r(j) * qp.lower[j] : -kInf;
    else if (r(j) < 0.0) bound += std::isfinite(qp.upper[j]) ? r(j) * qp.upper[j] : -kInf;
  }
  if (!quadratic.empty()) {
    const int k = static_cast<int>(quadratic.size());
    Eigen::MatrixXd pqq = Eigen::MatrixXd::Zero(k, k);
    for (const auto& e : qp.hessian) {
      if (position[e.row] < 0 || position[e.col] < 0) continue;
      const int a = position[e.row], b = position[e.col];
      pqq(a, b) += e.value;
      if (a != b) pqq(b, a) += e.value;
    }
    Eigen::VectorXd rq(k);
    for (int a = 0; a < k; ++a) rq(a) = r(quadratic[a]);
    const Eigen::LLT<Eigen::MatrixXd> llt(pqq);
    if (llt.info() != Eigen::Success) return std::nullopt;
    bound -= 0.5 * rq.dot(llt.solve(rq));  // min of 1/2 x'Px + r'x over R^k
  }
  if (!std::isfinite(bound)) return std::nullopt;
  return bound;
}

solvers::Solution RunRoundingPipeline(const Instance& instance, const RelaxationEngine& engine,
                                      const PipelineSettings& settings, const TimeBudget& budget) {
  solvers::Solution solution;
  solution.exact = false;
  const int horizon = instance.horizon;
  const formulation::ReachableSet reachable = formulation::ComputeReachableSet(instance);
  if (reachable.empty) {
    // (C1)-(C2) alone have no solution; a heuristic still only says `no_solution`.
    solution.status = solvers::Status::kNoSolution;
    solution.message = "no speed profile satisfies (C1)-(C2): v0 + A_min Ts > v_max";
    return solution;
  }
  const formulation::BigMEncoding encoding = formulation::EncodeBigM(instance, reachable);

  // 1. Relaxation.
  const RelaxationResult relaxation = engine(encoding.qp, budget);
  solution.nodes = 1;
  std::ostringstream note;
  note << "relaxation " << ToString(relaxation.status) << " (" << relaxation.message << ")";
  const bool usable = static_cast<int>(relaxation.x.size()) == encoding.qp.num_variables && AllFinite(relaxation.x);
  if (relaxation.status == RelaxationStatus::kOptimal && usable) {
    std::optional<double> bound = DualBound(encoding.qp, relaxation);
    if (!bound && std::isfinite(relaxation.objective)) bound = relaxation.objective;
    solution.bound = bound;
  }

  // 2. Rounding: D from the threshold, speeds for the side rule from the relaxed u.
  std::vector<int> rounded(horizon, instance.ego.lane);
  std::vector<double> relaxed_u(horizon, std::clamp(instance.ego.v, 0.0, instance.limits.v_max));
  if (usable) {
    for (int j = 1; j <= horizon; ++j) {
      rounded[j - 1] = relaxation.x[encoding.LaneIndex(j)] >= settings.threshold ? kOncomingLane : kOwnLane;
      relaxed_u[j - 1] = relaxation.x[encoding.UIndex(j)];
    }
  }
  auto sides_for = [&](const std::vector<int>& lane, bool consistent) {
    Sides sides = RoundSides(instance, reachable, lane, relaxed_u, consistent);
    if (settings.sides_from_binaries && usable) {
      for (int k = 0; k < static_cast<int>(encoding.sides.size()); ++k) {
        const auto [p, j] = encoding.sides[k];
        if (sides[p][j - 1] != 0) sides[p][j - 1] = relaxation.x[encoding.SideIndex(k)] >= 0.5 ? 1 : -1;
      }
    }
    return sides;
  };

  std::string last_failure;
  qp::ActiveSetSolver solver(settings.polish);
  // Polishes (lane, sides); keeps the plan when it is feasible and better than the one held.
  auto attempt = [&](const std::vector<int>& lane, const Sides& sides, const std::string& what) -> bool {
    ++solution.nodes;
    PolishResult polished = Polish(instance, lane, sides, solver);
    if (!polished.feasible) {
      last_failure = what + ": " + polished.message;
      return false;
    }
    if (solution.status == solvers::Status::kFeasible && !(polished.objective < solution.objective)) return true;
    solution.status = solvers::Status::kFeasible;
    solution.plan = std::move(polished.plan);
    solution.objective = polished.objective;
    solution.message = "plan from " + what + "; " + note.str();
    return true;
  };
  auto have_plan = [&] { return solution.status == solvers::Status::kFeasible; };
  // R1 / the sweep: every distinct relaxed D value above the floor as a threshold.
  auto sweep = [&] {
    std::vector<double> thresholds;
    for (int j = 1; j <= horizon; ++j) {
      const double d = relaxation.x[encoding.LaneIndex(j)];
      if (d > settings.sweep_floor) thresholds.push_back(std::min(d, 1.0));
    }
    std::sort(thresholds.begin(), thresholds.end());
    thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());
    std::vector<std::vector<int>> tried{rounded};
    for (double theta : thresholds) {
      if (budget.Expired()) return;
      std::vector<int> lane(horizon);
      for (int j = 1; j <= horizon; ++j)
        lane[j - 1] = relaxation.x[encoding.LaneIndex(j)] >= theta ? kOncomingLane : kOwnLane;
      if (std::find(tried.begin(), tried.end(), lane) != tried.end()) continue;
      tried.push_back(lane);
      std::ostringstream what;
      what << "threshold sweep (theta = " << theta << ")";
      attempt(lane, sides_for(lane, settings.consistent_sides), what.str());
      // Always-on sweep: both side rules (each wins on some instances; a polish costs ~0.1 ms).
      if (settings.threshold_sweep == ThresholdSweep::kAlways)
        attempt(lane, sides_for(lane, !settings.consistent_sides), what.str() + " other side rule");
    }
  };

  const bool timed_out = relaxation.status == RelaxationStatus::kTimeLimit || budget.Expired();
  if (!timed_out) {
    // 3. Polish of the rounded point (only when there is a relaxed point to round).
    if (usable) attempt(rounded, sides_for(rounded, settings.consistent_sides), "rounded relaxation");
    if (usable && settings.threshold_sweep == ThresholdSweep::kAlways) {
      attempt(rounded, sides_for(rounded, !settings.consistent_sides), "rounded relaxation, other side rule");
      sweep();
    }
    if (have_plan()) return solution;
    // 4. Repairs, the first that yields a plan wins.
    if (settings.repair || !usable) {
      if (usable && settings.threshold_sweep == ThresholdSweep::kRepair) sweep();
      if (have_plan()) return solution;
      const std::vector<int> keep(horizon, instance.ego.lane);
      if (!budget.Expired() &&
          attempt(keep, sides_for(keep, true), "repair R2 (keep lane " + std::to_string(instance.ego.lane) + ")"))
        return solution;
      for (int t = 1; t <= horizon && !budget.Expired(); ++t) {
        std::vector<int> lane = rounded;
        std::fill(lane.begin() + (t - 1), lane.end(), kOwnLane);
        if (lane == keep) continue;                // R2 tried it
        if (usable && lane == rounded) continue;  // the rounded point, already polished
        if (attempt(lane, sides_for(lane, settings.consistent_sides),
                    "repair R3 (own lane from step " + std::to_string(t) + ")"))
          return solution;
      }
    }
  }
  solution.status = NoPlanStatus(relaxation.status, budget.Expired());
  solution.message = note.str();
  if (budget.Expired()) solution.message += "; time limit reached";
  if (!last_failure.empty()) solution.message += "; last attempt " + last_failure;
  return solution;
}

}  // namespace overtake::rounding
