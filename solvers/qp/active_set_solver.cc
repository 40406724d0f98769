#include "solvers/qp/active_set_solver.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "solvers/qp/active_set_common.h"
#include "solvers/qp/kkt_residuals.h"

namespace overtake::qp {
namespace {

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

const QpResult& ActiveSetSolver::Solve(const QpProblem& problem, const WorkingSet* warm_start,
                                       const Eigen::VectorXd* primal_guess) {
  if (!BeginSolve(settings_, problem, result_, {&linear_, &center_, &step_, &gradient_})) return result_;
  const int n = problem.num_variables();
  std::string why;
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
  CollectWarmStart(
      constraints_, n, problem.num_rows(),
      [&](int r) { return IsSwitchedOff(problem.row_lower(r), problem.row_upper(r)); }, warm_start, primal_guess,
      settings_.primal_tolerance, warm_);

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
  const FinalStatus final_status = FinalStatusOf(status, proximal_limit_, unbounded_);
  Finish(problem, final_status.status, final_status.message);
  return result_;
}

DualStatus ActiveSetSolver::SolveProximal(const QpProblem& problem, const Eigen::VectorXd* primal_guess,
                                          int* iterations) {
  static const Eigen::VectorXd kEveryColumn;
  const int budget = settings_.max_iterations;
  return ProximalIterations(
      problem.q, problem.lower, problem.upper, kEveryColumn, rho_, primal_guess, settings_.max_proximal_iterations,
      settings_.proximal_step_tolerance,
      [&](int k, const Eigen::VectorXd& c) {
        return k == 0 ? dual_.Solve(constraints_, J0_, j0_stamp_, c, warm_, settings_, budget, iterations)
                      : dual_.Resolve(constraints_, c, settings_, budget, iterations);
      },
      [&]() -> const Eigen::VectorXd& { return dual_.x(); },
      [&](const Eigen::VectorXd& d) { return IsRecessionDirection(problem, d); }, center_, linear_, step_,
      &result_.proximal_iterations, &unbounded_, &proximal_limit_);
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
  ResetResult(result_, n, m, status, message);
  const bool has_point = status == QpStatus::kOptimal || status == QpStatus::kIterationLimit;
  if (has_point) {
    for (int k = 0; k < dual_.size(); ++k)
      RecordActive(result_, n, dual_.active(k).ref, dual_.active(k).equality, dual_.multiplier(k));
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
