#include "solvers/qp/sparse_dual_active_set.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overtake::qp {
namespace {

// r_k above this counts as positive in the ratio test (as in dual_active_set.cc).
constexpr double kPositiveRatio = 1e-12;

template <typename T>
void GrowTo(T& v, Eigen::Index size) {
  if (v.size() < size) v.conservativeResize(size);
}

}  // namespace

bool SparseDualActiveSet::Refresh(const SparseConstraintSet& constraints, WorkingSetKkt& kkt,
                                  const Eigen::VectorXd& c, const SparseQpSettings& settings) {
  const int q = kkt.size();
  GrowTo(rhs_, q);
  for (int k = 0; k < q; ++k) rhs_(k) = constraints.Rhs(kkt.active(k));
  f_ = -c;
  // [P N; N' 0] [x; y] = [-c; b] with u = -y:  P x + c = N u,  N'x = b.
  if (!kkt.Solve(f_, rhs_, x_, y_, settings.refinement_tolerance, settings.max_refinement_steps)) return false;
  GrowTo(u_, std::max(q, constraints.num_variables()));
  u_.head(q) = -y_.head(q);
  return true;
}

bool SparseDualActiveSet::Directions(const SparseConstraintSet& constraints, WorkingSetKkt& kkt, ConstraintRef ref,
                                     const SparseQpSettings& settings) {
  const int q = kkt.size();
  const int n = constraints.num_variables();
  f_.setZero(n);
  constraints.AddNormal(ref, 1.0, f_);
  GrowTo(w_, std::max(q, n));
  w_.head(q).setZero();
  if (!kkt.Solve(f_, w_, z_, r_, settings.refinement_tolerance, settings.max_refinement_steps)) return false;
  // n_p - N r = P̂ z (to the refinement's residual): the part of n_p the working set does not span.
  kkt.MultiplyHessian(z_, curvature_);
  const double outside = curvature_.norm();
  dependent_ = q >= n || outside <= settings.base.dependence_tolerance * f_.norm();
  null_part_ = dependent_ ? 0.0 : constraints.NormalDot(ref, z_);
  if (!dependent_ && !(null_part_ > 0.0)) dependent_ = true, null_part_ = 0.0;  // curvature lost to rounding
  return true;
}

bool SparseDualActiveSet::TryAppend(const SparseConstraintSet& constraints, WorkingSetKkt& kkt, ConstraintRef ref,
                                    bool equality, const SparseQpSettings& settings) {
  if (!Directions(constraints, kkt, ref, settings) || dependent_) return false;
  if (!kkt.Append(ref)) return false;
  equality_.push_back(equality);
  return true;
}

bool SparseDualActiveSet::Remove(WorkingSetKkt& kkt, int k) {
  const int q = kkt.size();
  equality_.erase(equality_.begin() + k);
  for (int i = k; i + 1 < q; ++i) u_(i) = u_(i + 1);
  return kkt.Remove(k);
}

bool SparseDualActiveSet::Seed(const SparseConstraintSet& constraints, WorkingSetKkt& kkt, const Eigen::VectorXd& c,
                               std::span<const ConstraintRef> warm, const SparseQpSettings& settings) {
  const auto& equalities = constraints.equalities();
  seed_.clear();
  for (const int e : equalities) seed_.push_back({e, -1});
  const std::size_t equality_count = seed_.size();
  // Fast path: one factorization with the equalities and the warm set.
  for (const ConstraintRef ref : warm)
    if (!constraints.IsEquality(ref.index)) seed_.push_back(ref);
  equality_.assign(seed_.size(), false);
  std::fill(equality_.begin(), equality_.begin() + equality_count, true);
  if (kkt.Reset(seed_) && Refresh(constraints, kkt, c, settings)) return true;

  // The set is dependent (and inconsistent): equalities first, then the warm set one at a time.
  seed_.resize(equality_count);
  equality_.assign(equality_count, true);
  if (!(kkt.Reset(seed_) && Refresh(constraints, kkt, c, settings))) {
    // The equalities themselves are dependent: one at a time, from P alone (which must then be definite).
    equality_.clear();
    if (!kkt.Reset({})) return false;
    for (const int e : equalities) TryAppend(constraints, kkt, {e, -1}, true, settings);
    if (!Refresh(constraints, kkt, c, settings)) return false;
    for (const int e : equalities) {
      const double bound = constraints.Bound({e, -1});
      if (std::abs(constraints.Activity(e, x_) - bound) > settings.base.primal_tolerance * std::max(1.0, std::abs(bound))) {
        inconsistent_ = true;  // a dependent equality that the others contradict
        return false;
      }
    }
  }
  for (const ConstraintRef ref : warm)
    if (!constraints.IsEquality(ref.index)) TryAppend(constraints, kkt, ref, false, settings);
  return Refresh(constraints, kkt, c, settings);
}

DualStatus SparseDualActiveSet::Solve(const SparseConstraintSet& constraints, WorkingSetKkt& kkt,
                                      const Eigen::VectorXd& c, std::span<const ConstraintRef> warm,
                                      const SparseQpSettings& settings, int budget, int* iterations) {
  inconsistent_ = false;
  if (!Seed(constraints, kkt, c, warm, settings))
    return inconsistent_ ? DualStatus::kInfeasible : DualStatus::kNumericalError;
  if (!DropNegativeMultipliers(constraints, kkt, c, settings, iterations)) return DualStatus::kNumericalError;
  return Iterate(constraints, kkt, c, settings, budget, iterations);
}

DualStatus SparseDualActiveSet::Resolve(const SparseConstraintSet& constraints, WorkingSetKkt& kkt,
                                        const Eigen::VectorXd& c, const SparseQpSettings& settings, int budget,
                                        int* iterations) {
  if (!Refresh(constraints, kkt, c, settings)) return DualStatus::kNumericalError;
  if (!DropNegativeMultipliers(constraints, kkt, c, settings, iterations)) return DualStatus::kNumericalError;
  return Iterate(constraints, kkt, c, settings, budget, iterations);
}

bool SparseDualActiveSet::DropNegativeMultipliers(const SparseConstraintSet& constraints, WorkingSetKkt& kkt,
                                                  const Eigen::VectorXd& c, const SparseQpSettings& settings,
                                                  int* iterations) {
  for (;;) {
    int most_negative = -1;
    double lowest = -settings.base.dual_tolerance;
    for (int k = 0; k < kkt.size(); ++k) {
      if (!equality_[k] && u_(k) < lowest) {
        lowest = u_(k);
        most_negative = k;
      }
    }
    if (most_negative < 0) return true;
    if (!Remove(kkt, most_negative)) return false;
    ++*iterations;
    if (!Refresh(constraints, kkt, c, settings)) return false;
  }
}

DualStatus SparseDualActiveSet::Iterate(const SparseConstraintSet& constraints, WorkingSetKkt& kkt,
                                        const Eigen::VectorXd& c, const SparseQpSettings& settings, int budget,
                                        int* iterations) {
  for (;;) {
    Violation violation = constraints.MostViolated(x_, settings.base.primal_tolerance);
    if (!violation.found) {
      // Converged: recompute (x, u) from the factor (removes the drift of the steps) and confirm.
      if (!Refresh(constraints, kkt, c, settings)) return DualStatus::kNumericalError;
      if (!DropNegativeMultipliers(constraints, kkt, c, settings, iterations)) return DualStatus::kNumericalError;
      violation = constraints.MostViolated(x_, settings.base.primal_tolerance);
      if (!violation.found) return DualStatus::kOptimal;
    }
    const DualStatus status = AddViolated(constraints, kkt, violation, settings, budget, iterations);
    if (status != DualStatus::kOptimal) return status;
  }
}

DualStatus SparseDualActiveSet::AddViolated(const SparseConstraintSet& constraints, WorkingSetKkt& kkt,
                                            Violation violation, const SparseQpSettings& settings, int budget,
                                            int* iterations) {
  double multiplier = 0.0;  // of the entering constraint p
  double amount = violation.amount;
  for (;;) {
    if (*iterations >= budget) return DualStatus::kIterationLimit;
    const int q = kkt.size();
    if (!Directions(constraints, kkt, violation.ref, settings)) return DualStatus::kNumericalError;
    int blocking = -1;
    double t1 = std::numeric_limits<double>::infinity();
    for (int k = 0; k < q; ++k) {
      if (equality_[k] || r_(k) <= kPositiveRatio) continue;
      const double ratio = u_(k) / r_(k);
      if (ratio < t1) {
        t1 = ratio;
        blocking = k;
      }
    }
    // n_p = N r with r <= 0 on the inequalities: no step satisfies p (Farkas).
    if (dependent_ && blocking < 0) return DualStatus::kInfeasible;
    const double t2 = dependent_ ? std::numeric_limits<double>::infinity() : amount / null_part_;
    const double t = std::min(t1, t2);
    if (!dependent_) x_.noalias() += t * z_;
    u_.head(q).noalias() -= t * r_.head(q);
    multiplier += t;
    ++*iterations;
    if (t2 <= t1) {
      if (!kkt.Append(violation.ref)) return DualStatus::kNumericalError;
      equality_.push_back(false);
      GrowTo(u_, q + 1);
      u_(q) = multiplier;
      return DualStatus::kOptimal;
    }
    // Partial step: the blocking multiplier reached zero; drop it and keep pushing on p.
    amount -= t * null_part_;
    if (!Remove(kkt, blocking)) return DualStatus::kNumericalError;
  }
}

}  // namespace overtake::qp
