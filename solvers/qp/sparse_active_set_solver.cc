#include "solvers/qp/sparse_active_set_solver.h"

#include <algorithm>
#include <cmath>

namespace overtake::qp {
namespace {

template <typename T>
void ResizeIfNeeded(T& v, Eigen::Index size) {
  if (v.size() != size) v.resize(size);
}

}  // namespace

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

void SparseActiveSetSolver::CollectWarmStart(const SparseQpProblem& problem, const WorkingSet* warm_start,
                                             const Eigen::VectorXd* primal_guess) {
  warm_.clear();
  const int n = problem.num_variables();
  const int m = problem.num_rows();
  auto add = [this](int c, signed char side) {
    const ConstraintRef ref{c, side};
    if (side != 0 && constraints_.HasSide(ref)) warm_.push_back(ref);
  };
  if (warm_start != nullptr && static_cast<int>(warm_start->bounds.size()) == n &&
      static_cast<int>(warm_start->rows.size()) == m) {
    for (int j = 0; j < n; ++j) add(j, warm_start->bounds[j] < 0 ? -1 : warm_start->bounds[j] > 0 ? 1 : 0);
    for (int r = 0; r < m; ++r) add(n + r, warm_start->rows[r] < 0 ? -1 : warm_start->rows[r] > 0 ? 1 : 0);
  } else if (primal_guess != nullptr && primal_guess->size() == n && primal_guess->allFinite()) {
    for (int c = 0; c < n + m; ++c) {
      if (c >= n && IsSwitchedOff(problem.row_lower(c - n), problem.row_upper(c - n))) continue;
      const double activity = constraints_.Activity(c, *primal_guess);
      for (const signed char side : {static_cast<signed char>(-1), static_cast<signed char>(1)}) {
        const ConstraintRef ref{c, side};
        if (!constraints_.HasSide(ref)) continue;
        const double bound = constraints_.Bound(ref);
        if (std::abs(activity - bound) <= settings_.base.primal_tolerance * std::max(1.0, std::abs(bound))) {
          warm_.push_back(ref);
          break;
        }
      }
    }
  }
}

const QpResult& SparseActiveSetSolver::Solve(const SparseQpProblem& problem, const WorkingSet* warm_start,
                                             const Eigen::VectorXd* primal_guess) {
  result_.iterations = 0;
  result_.proximal_iterations = 0;
  std::string why;
  if (!settings_.IsValid(&why) || !problem.IsWellFormed(&why)) {
    result_.status = QpStatus::kInvalidInput;
    result_.message = why;
    return result_;
  }
  const int n = problem.num_variables();
  ResizeIfNeeded(linear_, n);
  ResizeIfNeeded(center_, n);
  ResizeIfNeeded(step_, n);
  ResizeIfNeeded(gradient_, n);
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
  CollectWarmStart(problem, warm_start, primal_guess);

  int iterations = 0;
  unbounded_ = false;
  proximal_limit_ = false;
  const DualStatus status =
      rho_ == 0.0 ? dual_.Solve(constraints_, kkt_, problem.q, warm_, settings_, settings_.base.max_iterations, &iterations)
                  : SolveProximal(problem, primal_guess, &iterations);
  result_.iterations = iterations;
  result_.x = dual_.x();
  if (status == DualStatus::kInfeasible) {
    Finish(problem, QpStatus::kInfeasible, "a violated constraint is a nonnegative combination of active ones");
  } else if (status == DualStatus::kIterationLimit) {
    Finish(problem, QpStatus::kIterationLimit, "max_iterations reached");
  } else if (status == DualStatus::kNumericalError) {
    Finish(problem, QpStatus::kNumericalError, "the KKT refinement did not converge (CHOLMOD factor)");
  } else if (proximal_limit_) {
    Finish(problem, QpStatus::kIterationLimit, "max_proximal_iterations reached");
  } else if (unbounded_) {
    Finish(problem, QpStatus::kUnbounded, "recession direction with P d = 0 and q'd < 0");
  } else {
    Finish(problem, QpStatus::kOptimal, "optimal");
  }
  return result_;
}

DualStatus SparseActiveSetSolver::SolveProximal(const SparseQpProblem& problem, const Eigen::VectorXd* primal_guess,
                                                int* iterations) {
  const int n = problem.num_variables();
  if (primal_guess != nullptr && primal_guess->size() == n && primal_guess->allFinite()) {
    center_ = *primal_guess;
  } else {
    center_.setZero();
  }
  center_ = center_.cwiseMax(problem.lower).cwiseMin(problem.upper);
  const int budget = settings_.base.max_iterations;
  for (int k = 0; k < settings_.base.max_proximal_iterations; ++k) {
    // Proximal subproblem: min 1/2 x'(P + rho I)x + (q - rho x_k)'x.
    linear_ = problem.q - rho_ * (problem.proximal_weights.size() == 0
                                      ? center_
                                      : Eigen::VectorXd(problem.proximal_weights.cwiseProduct(center_)));
    const DualStatus status = k == 0 ? dual_.Solve(constraints_, kkt_, linear_, warm_, settings_, budget, iterations)
                                     : dual_.Resolve(constraints_, kkt_, linear_, settings_, budget, iterations);
    result_.proximal_iterations = k + 1;
    if (status != DualStatus::kOptimal) return status;
    step_ = dual_.x() - center_;
    // |x_{k+1} - x_k|_inf <= tolerance max(1, |x_{k+1}|_inf) over the columns with a proximal term.
    double moved = 0.0, size = 1.0;
    for (int j = 0; j < n; ++j) {
      if (problem.ProximalWeight(j) == 0.0) continue;
      moved = std::max(moved, std::abs(step_(j)));
      size = std::max(size, std::abs(dual_.x()(j)));
    }
    if (moved <= settings_.base.proximal_step_tolerance * size) return DualStatus::kOptimal;
    if (IsRecessionDirection(problem, step_)) {
      unbounded_ = true;
      return DualStatus::kOptimal;
    }
    center_ = dual_.x();
  }
  proximal_limit_ = true;
  return DualStatus::kOptimal;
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
  result_.status = status;
  result_.message = message;
  ResizeIfNeeded(result_.x, n);
  ResizeIfNeeded(result_.row_duals, m);
  ResizeIfNeeded(result_.bound_duals, n);
  result_.row_duals.setZero();
  result_.bound_duals.setZero();
  result_.working_set.bounds.assign(n, 0);
  result_.working_set.rows.assign(m, 0);
  const bool has_point = status == QpStatus::kOptimal || status == QpStatus::kIterationLimit;
  if (has_point) {
    for (int k = 0; k < dual_.size(); ++k) {
      const ConstraintRef ref = kkt_.active(k);
      // P x + q = Σ u_k n_k with n_k = -side a_k  =>  P x + q + Σ (side u_k) a_k = 0.
      const double y = ref.side * dual_.multiplier(k);
      signed char side = ref.side;
      if (dual_.is_equality(k)) side = y > 0.0 ? 1 : -1;
      if (ref.index < n) {
        result_.bound_duals(ref.index) += y;
        result_.working_set.bounds[ref.index] = side;
      } else {
        result_.row_duals(ref.index - n) += y;
        result_.working_set.rows[ref.index - n] = side;
      }
    }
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
