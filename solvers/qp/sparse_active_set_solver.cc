#include "solvers/qp/sparse_active_set_solver.h"

#include <algorithm>
#include <cmath>

#include "solvers/qp/active_set_common.h"

namespace overtake::qp {
SparseActiveSetSolver::SparseActiveSetSolver(SparseQpSettings settings) : settings_(settings) {}

bool SparseActiveSetSolver::DecideDefiniteness(const SparseQpProblem& problem) {
  key_.clear();
  key_.push_back(problem.num_variables());
  for (const formulation::SparseEntry& e : problem.hessian) key_.insert(key_.end(), {double(e.row), double(e.col), e.value});
  for (const int e : constraints_.equalities()) {
    key_.push_back(-1.0 - e);
    for (const RowTerm& t : constraints_.Terms(e)) key_.insert(key_.end(), {double(t.col), t.value});
  }
  if (key_ == definiteness_key_) return true;
  definiteness_key_.clear();
  const double scale = std::max(1.0, problem.MaxDiagonal());
  equalities_.clear();
  for (const int e : constraints_.equalities()) equalities_.push_back({e, -1});
  kkt_.Prepare(problem, constraints_, 0.0, settings_.regularization);
  rho_ = 0.0;
  if (!kkt_.Reset(equalities_) || kkt_.min_pivot() < settings_.pd_pivot_tolerance * scale) {
    rho_ = settings_.base.proximal_weight * scale;
    kkt_.Prepare(problem, constraints_, rho_, settings_.regularization);
    if (!kkt_.Reset(equalities_)) return false;
  }
  definiteness_key_ = key_;
  return true;
}

const QpResult& SparseActiveSetSolver::Solve(const SparseQpProblem& problem, const WorkingSet* warm_start,
                                             const Eigen::VectorXd* primal_guess) {
  if (!BeginSolve(settings_, problem, result_, {&linear_, &center_, &step_, &gradient_})) return result_;
  const int n = problem.num_variables();
  std::string why;
  if (!constraints_.Build(problem, &why)) {
    result_.x.setZero(n);
    Finish(problem, QpStatus::kInfeasible, "a bound pair is contradictory");
    return result_;
  }
  if (!DecideDefiniteness(problem)) {
    result_.x.setZero(n);
    Finish(problem, QpStatus::kNumericalError, "P + rho I is not positive definite (CHOLMOD LDL' failed)");
    return result_;
  }
  kkt_.Prepare(problem, constraints_, rho_, settings_.regularization);
  CollectWarmStart(
      constraints_, n, problem.num_rows(),
      [&](int r) { return IsSwitchedOff(problem.row_lower(r), problem.row_upper(r)); }, warm_start, primal_guess,
      settings_.base.primal_tolerance, warm_);

  int iterations = 0;
  unbounded_ = false;
  proximal_limit_ = false;
  const DualStatus status =
      rho_ == 0.0 ? dual_.Solve(constraints_, kkt_, problem.q, warm_, settings_, settings_.base.max_iterations, &iterations)
                  : SolveProximal(problem, primal_guess, &iterations);
  result_.iterations = iterations;
  result_.x = dual_.x();
  const FinalStatus final_status = FinalStatusOf(status, proximal_limit_, unbounded_);
  Finish(problem, final_status.status, final_status.message);
  return result_;
}

DualStatus SparseActiveSetSolver::SolveProximal(const SparseQpProblem& problem, const Eigen::VectorXd* primal_guess,
                                                int* iterations) {
  const int budget = settings_.base.max_iterations;
  return ProximalIterations(
      problem.q, problem.lower, problem.upper, problem.proximal_weights, rho_, primal_guess,
      settings_.base.max_proximal_iterations, settings_.base.proximal_step_tolerance,
      [&](int k, const Eigen::VectorXd& c) {
        return k == 0 ? dual_.Solve(constraints_, kkt_, c, warm_, settings_, budget, iterations)
                      : dual_.Resolve(constraints_, kkt_, c, settings_, budget, iterations);
      },
      [&]() -> const Eigen::VectorXd& { return dual_.x(); },
      [&](const Eigen::VectorXd& d) { return IsRecessionDirection(problem, d); }, center_, linear_, step_,
      &result_.proximal_iterations, &unbounded_, &proximal_limit_);
}

bool SparseActiveSetSolver::IsRecessionDirection(const SparseQpProblem& problem, const Eigen::VectorXd& d) {
  constexpr double kRelative = 1e-9;
  const double size = d.norm();
  if (!(problem.q.dot(d) < -kRelative * problem.q.norm() * size)) return false;
  problem.MultiplyHessian(d, gradient_);
  double max_p = 0.0;
  for (const formulation::SparseEntry& e : problem.hessian) max_p = std::max(max_p, std::abs(e.value));
  if (gradient_.lpNorm<Eigen::Infinity>() > kRelative * size * std::max(1.0, max_p)) return false;
  const int n = problem.num_variables();
  for (int c = 0; c < n + problem.num_rows(); ++c) {
    for (const signed char side : {static_cast<signed char>(-1), static_cast<signed char>(1)}) {
      const ConstraintRef ref{c, side};
      if (!constraints_.HasSide(ref)) continue;
      double along = 0.0, squared = 0.0;
      for (const RowTerm& t : constraints_.Terms(c)) {
        along += t.value * d(t.col);
        squared += t.value * t.value;
      }
      if (side * along > kRelative * size * std::sqrt(squared)) return false;
    }
  }
  return true;
}

void SparseActiveSetSolver::Finish(const SparseQpProblem& problem, QpStatus status, const char* message) {
  const int n = problem.num_variables();
  const int m = problem.num_rows();
  ResetResult(result_, n, m, status, message);
  const bool has_point = status == QpStatus::kOptimal || status == QpStatus::kIterationLimit;
  if (has_point) {
    for (int k = 0; k < dual_.size(); ++k) RecordActive(result_, n, kkt_.active(k), dual_.is_equality(k), dual_.multiplier(k));
  }
  if (settings_.base.compute_residuals && has_point) {
    problem.MultiplyHessian(result_.x, gradient_);
    result_.objective = 0.5 * result_.x.dot(gradient_) + problem.q.dot(result_.x);
    double primal = 0.0;
    for (int j = 0; j < n; ++j)
      primal = std::max({primal, problem.lower(j) - result_.x(j), result_.x(j) - problem.upper(j)});
    gradient_ += problem.q + result_.bound_duals;
    for (int r = 0; r < m; ++r) {
      if (IsSwitchedOff(problem.row_lower(r), problem.row_upper(r))) continue;
      const double activity = problem.RowDot(r, result_.x);
      primal = std::max({primal, problem.row_lower(r) - activity, activity - problem.row_upper(r)});
      for (const RowTerm& t : problem.rows[r]) gradient_(t.col) += t.value * result_.row_duals(r);
    }
    result_.primal_residual = primal;
    result_.dual_residual = gradient_.lpNorm<Eigen::Infinity>();
  } else {
    result_.objective = std::numeric_limits<double>::quiet_NaN();
    result_.primal_residual = std::numeric_limits<double>::quiet_NaN();
    result_.dual_residual = std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace overtake::qp
