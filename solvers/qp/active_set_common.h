// What the dense (active_set_solver.h) and the sparse (sparse_active_set_solver.h) active-set
// solvers share around their dual iterations: the warm start they collect, the status a run of
// iterations ends in, and how the working set's multipliers become a QpResult.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "solvers/qp/constraint_set.h"
#include "solvers/qp/dual_active_set.h"
#include "solvers/qp/qp_result.h"

namespace overtake::qp {

// The constraints to seed the dual method with: those of `warm_start` (when its sizes are n and m)
// on a finite side, else the first side of each constraint active at `primal_guess` (|a_c'x - bound|
// <= primal_tolerance max(1, |bound|)), else none. `Constraints` is a ConstraintSet or a
// SparseConstraintSet; `switched_off(r)` tells a row without bounds.
template <class Constraints, class SwitchedOff>
void CollectWarmStart(const Constraints& constraints, int n, int m, SwitchedOff switched_off,
                      const WorkingSet* warm_start, const Eigen::VectorXd* primal_guess, double primal_tolerance,
                      std::vector<ConstraintRef>& warm) {
  warm.clear();
  auto add = [&](int c, signed char side) {
    const ConstraintRef ref{c, side};
    if (side != 0 && constraints.HasSide(ref)) warm.push_back(ref);
  };
  auto sign = [](signed char s) { return static_cast<signed char>(s < 0 ? -1 : s > 0 ? 1 : 0); };
  if (warm_start != nullptr && static_cast<int>(warm_start->bounds.size()) == n &&
      static_cast<int>(warm_start->rows.size()) == m) {
    for (int j = 0; j < n; ++j) add(j, sign(warm_start->bounds[j]));
    for (int r = 0; r < m; ++r) add(n + r, sign(warm_start->rows[r]));
  } else if (primal_guess != nullptr && primal_guess->size() == n && primal_guess->allFinite()) {
    for (int c = 0; c < n + m; ++c) {
      if (c >= n && switched_off(c - n)) continue;
      const double activity = constraints.Activity(c, *primal_guess);
      for (const signed char side : {static_cast<signed char>(-1), static_cast<signed char>(1)}) {
        const ConstraintRef ref{c, side};
        if (!constraints.HasSide(ref)) continue;
        const double bound = constraints.Bound(ref);
        if (std::abs(activity - bound) <= primal_tolerance * std::max(1.0, std::abs(bound))) {
          warm.push_back(ref);
          break;
        }
      }
    }
  }
}

// The start of a Solve: zeroes the counters and sizes `workspaces` to n; false (the result
// kInvalidInput, with the reason) when the settings or the problem are not valid.
template <class Settings, class Problem>
bool BeginSolve(const Settings& settings, const Problem& problem, QpResult& result,
                std::initializer_list<Eigen::VectorXd*> workspaces) {
  result.iterations = 0;
  result.proximal_iterations = 0;
  std::string why;
  if (!settings.IsValid(&why) || !problem.IsWellFormed(&why)) {
    result.status = QpStatus::kInvalidInput;
    result.message = why;
    return false;
  }
  for (Eigen::VectorXd* v : workspaces)
    if (v->size() != problem.num_variables()) v->resize(problem.num_variables());
  return true;
}

// Proximal point iterations for a singular P:
//   x_{k+1} = argmin 1/2 x'Px + q'x + rho/2 |x - x_k|_D^2  over the feasible set,
// D = diag(weights) (all ones when `weights` is empty), from x_0 = the guess (or 0) clipped to
// the bounds. `solve(k, c)` solves subproblem k with linear term c = q - rho D x_k (k > 0 warm from
// the last) and `point()` is its minimizer. Stops when |x_{k+1} - x_k|_inf <= step_tolerance
// max(1, |x_{k+1}|_inf) over the columns with a weight, at a recession direction (*unbounded), or
// after max_iterations (*limit); returns the first status that is not kOptimal.
template <class Solve, class Point, class IsRecession>
DualStatus ProximalIterations(const Eigen::VectorXd& q, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                              const Eigen::VectorXd& weights, double rho, const Eigen::VectorXd* primal_guess,
                              int max_iterations, double step_tolerance, Solve solve, Point point,
                              IsRecession is_recession, Eigen::VectorXd& center, Eigen::VectorXd& linear,
                              Eigen::VectorXd& step, int* proximal_iterations, bool* unbounded, bool* limit) {
  const Eigen::Index n = q.size();
  if (primal_guess != nullptr && primal_guess->size() == n && primal_guess->allFinite()) center = *primal_guess;
  else center.setZero();
  center = center.cwiseMax(lower).cwiseMin(upper);
  for (int k = 0; k < max_iterations; ++k) {
    if (weights.size() == 0) linear = q - rho * center;
    else linear = q - rho * weights.cwiseProduct(center);
    const DualStatus status = solve(k, linear);
    *proximal_iterations = k + 1;
    if (status != DualStatus::kOptimal) return status;
    const Eigen::VectorXd& x = point();
    step = x - center;
    double moved = 0.0, size = 1.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (weights.size() != 0 && weights(j) == 0.0) continue;
      moved = std::max(moved, std::abs(step(j)));
      size = std::max(size, std::abs(x(j)));
    }
    if (moved <= step_tolerance * size) return DualStatus::kOptimal;
    if (is_recession(step)) {
      *unbounded = true;
      return DualStatus::kOptimal;
    }
    center = x;
  }
  *limit = true;
  return DualStatus::kOptimal;
}

struct FinalStatus {
  QpStatus status;
  const char* message;
};
// The QP status of a run that ended in `status` (and, for proximal runs, hit the proximal
// iteration cap or found a recession direction).
FinalStatus FinalStatusOf(DualStatus status, bool proximal_limit, bool unbounded);

// Sizes the result's x, multipliers and working set for n variables and m rows, all zero.
void ResetResult(QpResult& result, int n, int m, QpStatus status, const char* message);
// Records active constraint `ref` with multiplier u >= 0 (free for an equality): with its normal
// -side a, P x + q = Σ u n  gives the result's convention P x + q + A'y + w = 0 with y = side u.
void RecordActive(QpResult& result, int n, ConstraintRef ref, bool equality, double multiplier);

}  // namespace overtake::qp
