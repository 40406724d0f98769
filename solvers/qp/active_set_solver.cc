#include "solvers/qp/active_set_solver.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "solvers/qp/kkt_residuals.h"

namespace overtake::qp {
namespace {

template <typename T>
void ResizeIfNeeded(T& v, Eigen::Index size) {
  if (v.size() != size) v.resize(size);
}

bool SameBits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

}  // namespace

ActiveSetSolver::ActiveSetSolver(QpSettings settings) : settings_(settings) {}

bool ActiveSetSolver::FactorizeIfChanged(const Eigen::MatrixXd& P) {
  if (hessian_valid_ && SameBits(P, factorized_P_)) return true;
  hessian_valid_ = false;
  const Eigen::Index n = P.rows();
  factorized_P_ = P;
  const double scale = std::max(1.0, P.diagonal().maxCoeff());
  rho_ = 0.0;
  cholesky_.compute(P);
  bool definite = cholesky_.info() == Eigen::Success;
  if (definite && n > 0) {
    const double min_pivot = cholesky_.matrixLLT().diagonal().array().square().minCoeff();
    definite = min_pivot >= settings_.pd_tolerance * scale;
  }
  if (!definite) {
    rho_ = settings_.proximal_weight * scale;
    cholesky_.compute(P + rho_ * Eigen::MatrixXd::Identity(n, n));
    if (cholesky_.info() != Eigen::Success) return false;
  }
  J0_.setIdentity(n, n);
  cholesky_.matrixU().solveInPlace(J0_);  // L' J0 = I
  hessian_valid_ = true;
  ++j0_stamp_;
  return true;
}

void ActiveSetSolver::CollectWarmStart(const QpProblem& problem, const WorkingSet* warm_start,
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
    // The constraints active at the guess.
    for (int c = 0; c < n + m; ++c) {
      if (c >= n && IsSwitchedOff(problem.row_lower(c - n), problem.row_upper(c - n))) continue;
      const double activity = constraints_.Activity(c, *primal_guess);
      for (const signed char side : {static_cast<signed char>(-1), static_cast<signed char>(1)}) {
        const ConstraintRef ref{c, side};
        if (!constraints_.HasSide(ref)) continue;
        const double bound = constraints_.Bound(ref);
        if (std::abs(activity - bound) <= settings_.primal_tolerance * std::max(1.0, std::abs(bound))) {
          warm_.push_back(ref);
          break;
        }
      }
    }
  }
}

const QpResult& ActiveSetSolver::Solve(const QpProblem& problem, const WorkingSet* warm_start,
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
  dual_.Reserve(n);
  if (!FactorizeIfChanged(problem.P)) {
    Finish(problem, QpStatus::kNumericalError, "P is not positive semidefinite (Cholesky of P + rho I failed)");
    return result_;
  }
  if (!constraints_.Build(problem, &why)) {
    result_.x.setZero(n);
    Finish(problem, QpStatus::kInfeasible, "a bound pair is contradictory");
    return result_;
  }
  CollectWarmStart(problem, warm_start, primal_guess);

  int iterations = 0;
  unbounded_ = false;
  proximal_limit_ = false;
  DualStatus status;
  if (rho_ == 0.0) {
    status = dual_.Solve(constraints_, J0_, j0_stamp_, problem.q, warm_, settings_, settings_.max_iterations, &iterations);
  } else {
    status = SolveProximal(problem, primal_guess, &iterations);
  }
  result_.iterations = iterations;
  result_.x = dual_.x();
  if (status == DualStatus::kInfeasible) {
    Finish(problem, QpStatus::kInfeasible, "a violated constraint is a nonnegative combination of active ones");
  } else if (status == DualStatus::kIterationLimit) {
    Finish(problem, QpStatus::kIterationLimit, "max_iterations reached");
  } else if (proximal_limit_) {
    Finish(problem, QpStatus::kIterationLimit, "max_proximal_iterations reached");
  } else if (unbounded_) {
    Finish(problem, QpStatus::kUnbounded, "recession direction with P d = 0 and q'd < 0");
  } else {
    Finish(problem, QpStatus::kOptimal, "optimal");
  }
  return result_;
}

DualStatus ActiveSetSolver::SolveProximal(const QpProblem& problem, const Eigen::VectorXd* primal_guess,
                                          int* iterations) {
  const int n = problem.num_variables();
  if (primal_guess != nullptr && primal_guess->size() == n && primal_guess->allFinite()) {
    center_ = *primal_guess;
  } else {
    center_.setZero();
  }
  center_ = center_.cwiseMax(problem.lower).cwiseMin(problem.upper);
  for (int k = 0; k < settings_.max_proximal_iterations; ++k) {
    // Proximal subproblem: min 1/2 x'(P + rho I)x + (q - rho x_k)'x.
    linear_ = problem.q - rho_ * center_;
    const DualStatus status =
        k == 0 ? dual_.Solve(constraints_, J0_, j0_stamp_, linear_, warm_, settings_, settings_.max_iterations, iterations)
               : dual_.Resolve(constraints_, linear_, settings_, settings_.max_iterations, iterations);
    result_.proximal_iterations = k + 1;
    if (status != DualStatus::kOptimal) return status;
    step_ = dual_.x() - center_;
    const double moved = step_.lpNorm<Eigen::Infinity>();
    if (moved <= settings_.proximal_step_tolerance * std::max(1.0, dual_.x().lpNorm<Eigen::Infinity>())) {
      return DualStatus::kOptimal;
    }
    if (IsRecessionDirection(problem, step_)) {
      unbounded_ = true;
      return DualStatus::kOptimal;
    }
    center_ = dual_.x();
  }
  proximal_limit_ = true;
  return DualStatus::kOptimal;
}

bool ActiveSetSolver::IsRecessionDirection(const QpProblem& problem, const Eigen::VectorXd& d) {
  constexpr double kRelative = 1e-9;
  const double size = d.norm();
  if (!(problem.q.dot(d) < -kRelative * problem.q.norm() * size)) return false;
  gradient_.noalias() = problem.P * d;
  if (gradient_.lpNorm<Eigen::Infinity>() > kRelative * size * std::max(1.0, problem.P.lpNorm<Eigen::Infinity>()))
    return false;
  const int n = problem.num_variables();
  for (int c = 0; c < n + problem.num_rows(); ++c) {
    for (const signed char side : {static_cast<signed char>(-1), static_cast<signed char>(1)}) {
      const ConstraintRef ref{c, side};
      if (!constraints_.HasSide(ref)) continue;
      const double along = c < n ? d(c) : problem.A.row(c - n).dot(d);
      const double scale = c < n ? 1.0 : problem.A.row(c - n).norm();
      // n'd >= 0 for n = -side a: side * a'd <= 0.
      if (side * along > kRelative * size * scale) return false;
    }
  }
  return true;
}

void ActiveSetSolver::Finish(const QpProblem& problem, QpStatus status, const char* message) {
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
      const ActiveConstraint& active = dual_.active(k);
      // Px + q = sum_k u_k n_k with n_k = -side a_k  =>  Px + q + sum_k (side u_k) a_k = 0.
      const double y = active.ref.side * dual_.multiplier(k);
      const int c = active.ref.index;
      signed char side = active.ref.side;
      if (active.equality) side = y > 0.0 ? 1 : -1;
      if (c < n) {
        result_.bound_duals(c) += y;
        result_.working_set.bounds[c] = side;
      } else {
        result_.row_duals(c - n) += y;
        result_.working_set.rows[c - n] = side;
      }
    }
  }
  if (settings_.compute_residuals && has_point) {
    gradient_.noalias() = problem.P * result_.x;
    result_.objective = 0.5 * result_.x.dot(gradient_) + problem.q.dot(result_.x);
    result_.primal_residual = PrimalResidual(problem, result_.x);
    result_.dual_residual = DualResidual(problem, result_.x, result_.row_duals, result_.bound_duals, gradient_);
  } else {
    result_.objective = std::numeric_limits<double>::quiet_NaN();
    result_.primal_residual = std::numeric_limits<double>::quiet_NaN();
    result_.dual_residual = std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace overtake::qp
