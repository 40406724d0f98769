#include "solvers/qp/dual_active_set.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace overtake::qp {
namespace {

// r_k above this counts as positive in the ratio test (r is dimensionless: normal per active normal).
constexpr double kPositiveRatio = 1e-12;

}  // namespace

void DualActiveSet::Reserve(int n) {
  factorization_.Reserve(n);
  active_.reserve(n);
  for (Eigen::VectorXd* v : {&x_, &u_, &d_, &z_, &r_, &w_, &rhs_}) {
    if (v->size() != n) v->resize(n);
  }
}

bool DualActiveSet::TryAppend(const ConstraintSet& constraints, ConstraintRef ref, bool equality,
                              double dependence_tolerance) {
  const int q = factorization_.size();
  const int n = factorization_.dimension();
  if (q == n) return false;
  constraints.ProjectNormal(ref, factorization_.J(), d_);
  const double null_part = d_.tail(n - q).squaredNorm();
  if (null_part <= dependence_tolerance * dependence_tolerance * d_.squaredNorm()) return false;
  rhs_(q) = constraints.Rhs(ref);
  factorization_.Append(d_);
  active_.push_back({ref, equality});
  return true;
}

void DualActiveSet::Remove(int k) {
  const int q = factorization_.size();
  factorization_.Remove(k);
  active_.erase(active_.begin() + k);
  for (int i = k; i + 1 < q; ++i) {
    u_(i) = u_(i + 1);
    rhs_(i) = rhs_(i + 1);
  }
}

void DualActiveSet::Refresh(const ConstraintSet&, const Eigen::VectorXd& c) {
  factorization_.EqualityConstrainedSolution(c, rhs_, w_, x_, u_);
}

void DualActiveSet::DropNegativeMultipliers(const ConstraintSet& constraints, const Eigen::VectorXd& c,
                                            const QpSettings& settings, int* iterations) {
  for (;;) {
    int most_negative = -1;
    double lowest = -settings.dual_tolerance;
    for (int k = 0; k < factorization_.size(); ++k) {
      if (!active_[k].equality && u_(k) < lowest) {
        lowest = u_(k);
        most_negative = k;
      }
    }
    if (most_negative < 0) return;
    Remove(most_negative);
    ++*iterations;
    Refresh(constraints, c);
  }
}

void DualActiveSet::SeedKey(const ConstraintSet& constraints, std::uint64_t j0_stamp,
                            std::span<const ConstraintRef> warm, double dependence_tolerance,
                            std::vector<std::uint64_t>& key) const {
  key.clear();
  key.push_back(j0_stamp);
  key.push_back(std::bit_cast<std::uint64_t>(dependence_tolerance));
  auto add = [&](ConstraintRef ref, bool equality) {
    const int side = equality ? 0 : ref.side + 2;  // 0 equality, 1 lower, 3 upper
    key.push_back(static_cast<std::uint64_t>(ref.index) << 2 | static_cast<std::uint64_t>(side));
    key.push_back(constraints.NormalStamp(ref.index));
  };
  for (const int e : constraints.equalities()) add({e, -1}, true);
  for (const ConstraintRef ref : warm) {
    if (!constraints.IsEquality(ref.index)) add(ref, false);
  }
}

bool DualActiveSet::Seed(const ConstraintSet& constraints, const Eigen::MatrixXd& J0, const Eigen::VectorXd& c,
                         std::span<const ConstraintRef> warm, const QpSettings& settings) {
  factorization_.Reset(J0);
  active_.clear();
  bool skipped_equality = false;
  for (const int e : constraints.equalities()) {
    skipped_equality |= !TryAppend(constraints, {e, -1}, true, settings.dependence_tolerance);
  }
  if (skipped_equality) {
    // A dependent equality must agree with the others: n_e = N r and b_e != r'b_N is a certificate.
    Refresh(constraints, c);
    for (const int e : constraints.equalities()) {
      const double bound = constraints.Bound({e, -1});
      const double gap = std::abs(constraints.Activity(e, x_) - bound);
      if (gap > settings.primal_tolerance * std::max(1.0, std::abs(bound))) {
        blocking_ = {e, -1};
        return false;
      }
    }
  }
  for (const ConstraintRef ref : warm) {
    if (!constraints.IsEquality(ref.index)) TryAppend(constraints, ref, false, settings.dependence_tolerance);
  }
  return true;
}

DualStatus DualActiveSet::Solve(const ConstraintSet& constraints, const Eigen::MatrixXd& J0, std::uint64_t j0_stamp,
                                const Eigen::VectorXd& c, std::span<const ConstraintRef> warm,
                                const QpSettings& settings, int budget, int* iterations) {
  SeedKey(constraints, j0_stamp, warm, settings.dependence_tolerance, key_);
  if (j0_stamp != 0 && key_ == seed_key_) {
    factorization_ = seed_factorization_;
    active_ = seed_active_;
    // The right-hand sides are the bounds, which the key does not cover.
    for (int k = 0; k < factorization_.size(); ++k) rhs_(k) = constraints.Rhs(active_[k].ref);
  } else {
    seed_key_.clear();
    if (!Seed(constraints, J0, c, warm, settings)) return DualStatus::kInfeasible;
    const auto appended_equalities =
        std::count_if(active_.begin(), active_.end(), [](const ActiveConstraint& a) { return a.equality; });
    if (j0_stamp != 0 && appended_equalities == static_cast<std::ptrdiff_t>(constraints.equalities().size())) {
      // Every equality went in, so no consistency check depends on the bounds: cache the seed.
      seed_key_ = key_;
      seed_factorization_ = factorization_;
      seed_active_ = active_;
    }
  }
  return Resolve(constraints, c, settings, budget, iterations);
}

DualStatus DualActiveSet::Resolve(const ConstraintSet& constraints, const Eigen::VectorXd& c,
                                  const QpSettings& settings, int budget, int* iterations) {
  Refresh(constraints, c);
  DropNegativeMultipliers(constraints, c, settings, iterations);
  return Iterate(constraints, c, settings, budget, iterations);
}

DualStatus DualActiveSet::Iterate(const ConstraintSet& constraints, const Eigen::VectorXd& c,
                                  const QpSettings& settings, int budget, int* iterations) {
  for (;;) {
    Violation violation = constraints.MostViolated(x_, settings.primal_tolerance);
    if (!violation.found) {
      // Converged: recompute (x, u) from the factorization and confirm.
      Refresh(constraints, c);
      DropNegativeMultipliers(constraints, c, settings, iterations);
      violation = constraints.MostViolated(x_, settings.primal_tolerance);
      if (!violation.found) return DualStatus::kOptimal;
    }
    const DualStatus status = AddViolated(constraints, violation, settings, budget, iterations);
    if (status != DualStatus::kOptimal) return status;
  }
}

DualStatus DualActiveSet::AddViolated(const ConstraintSet& constraints, Violation violation,
                                      const QpSettings& settings, int budget, int* iterations) {
  const int n = factorization_.dimension();
  const double tolerance_squared = settings.dependence_tolerance * settings.dependence_tolerance;
  double multiplier = 0.0;  // of the entering constraint p
  double amount = violation.amount;
  for (;;) {
    if (*iterations >= budget) return DualStatus::kIterationLimit;
    const int q = factorization_.size();
    constraints.ProjectNormal(violation.ref, factorization_.J(), d_);
    const double null_part = d_.tail(n - q).squaredNorm();  // = n_p' z
    const bool dependent = q == n || null_part <= tolerance_squared * d_.squaredNorm();
    factorization_.SolveR(d_, r_);
    int blocking = -1;
    double t1 = std::numeric_limits<double>::infinity();
    for (int k = 0; k < q; ++k) {
      if (active_[k].equality || r_(k) <= kPositiveRatio) continue;
      const double ratio = u_(k) / r_(k);
      if (ratio < t1) {
        t1 = ratio;
        blocking = k;
      }
    }
    if (dependent && blocking < 0) {
      blocking_ = violation.ref;
      return DualStatus::kInfeasible;
    }
    const double t2 = dependent ? std::numeric_limits<double>::infinity() : amount / null_part;
    const double t = std::min(t1, t2);
    if (!dependent) {
      factorization_.NullSpaceStep(d_, z_);
      x_.noalias() += t * z_;
    }
    u_.head(q).noalias() -= t * r_.head(q);
    multiplier += t;
    ++*iterations;
    if (t2 <= t1) {
      rhs_(q) = constraints.Rhs(violation.ref);
      u_(q) = multiplier;
      factorization_.Append(d_);
      active_.push_back({violation.ref, false});
      return DualStatus::kOptimal;
    }
    // Partial step: the blocking multiplier reached zero; drop it and keep pushing on p.
    amount -= t * null_part;
    Remove(blocking);
  }
}

}  // namespace overtake::qp
