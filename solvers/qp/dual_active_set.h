// Goldfarb-Idnani dual active-set iterations for  min 1/2 x'Hx + c'x  over a ConstraintSet, with H
// positive definite given by J0 = L^{-T} (H = L L').
//
// Invariant: x minimizes the objective subject to the working set as equalities, with multipliers
// u >= 0 on its inequalities (dual feasible). Each iteration picks the most violated constraint p
// and moves along the primal direction z = J2 J2' n_p and dual direction r = R^{-1} J1' n_p:
//   full step t2 = violation / (n_p'z) makes p active; partial step t1 = min{u_k / r_k : r_k > 0}
//   drops the blocking k first. If z = 0 (n_p depends on the working set) and no r_k > 0, then
//   n_p = N r with r <= 0 on inequalities: a Farkas certificate that p cannot be satisfied.
// Warm start: the given constraints are put in the working set as equalities, then the negative
// multipliers are dropped one at a time (each time re-solving), which restores the invariant.
// Seed cache: the factorization reached after putting the equalities and `warm` in (O(q n^2) of
// Givens rotations) is kept, keyed on the J0 it started from, the constraints tried in order and
// their normals' stamps; a later Solve with the same key (branch-and-bound siblings start from
// the same parent working set, only bounds differ) copies it (O(n^2)) instead. The rotations are
// a function of the key alone, so the copy is bitwise the factorization they would produce.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "solvers/qp/active_set_factorization.h"
#include "solvers/qp/constraint_set.h"
#include "solvers/qp/qp_settings.h"

namespace overtake::qp {

// kNumericalError: only the sparse path (sparse_dual_active_set.h), when its KKT factor breaks down.
enum class DualStatus { kOptimal, kInfeasible, kIterationLimit, kNumericalError };

struct ActiveConstraint {
  ConstraintRef ref;
  bool equality = false;
};

class DualActiveSet {
 public:
  void Reserve(int n);

  // Starts from J0 with the problem's equalities and then `warm` in the working set (constraints
  // that are dependent or absent are skipped). `iterations` counts adds + drops, capped by `budget`.
  // `j0_stamp` identifies J0: equal stamps promise bitwise equal J0 (0: no promise, no seed cache).
  DualStatus Solve(const ConstraintSet& constraints, const Eigen::MatrixXd& J0, std::uint64_t j0_stamp,
                   const Eigen::VectorXd& c, std::span<const ConstraintRef> warm, const QpSettings& settings,
                   int budget, int* iterations);
  // Same, but keeps the working set and factorization of the previous call (only c changed).
  DualStatus Resolve(const ConstraintSet& constraints, const Eigen::VectorXd& c, const QpSettings& settings,
                     int budget, int* iterations);

  const Eigen::VectorXd& x() const { return x_; }
  int size() const { return factorization_.size(); }
  const ActiveConstraint& active(int k) const { return active_[k]; }
  double multiplier(int k) const { return u_(k); }
  // After kInfeasible: the constraint that could not be satisfied.
  ConstraintRef blocking() const { return blocking_; }

 private:
  // The key of the seed: J0's stamp, then per constraint tried (equalities, then warm) its index,
  // side and normal stamp (side 0 marks an equality).
  void SeedKey(const ConstraintSet& constraints, std::uint64_t j0_stamp, std::span<const ConstraintRef> warm,
               double dependence_tolerance, std::vector<std::uint64_t>& key) const;
  // Puts the equalities and then `warm` into the working set; false if a dependent equality is
  // inconsistent (blocking_ names it).
  bool Seed(const ConstraintSet& constraints, const Eigen::MatrixXd& J0, const Eigen::VectorXd& c,
            std::span<const ConstraintRef> warm, const QpSettings& settings);
  // Appends ref unless its normal depends on the working set (|J2'n| <= dependence_tolerance |J'n|).
  bool TryAppend(const ConstraintSet& constraints, ConstraintRef ref, bool equality, double dependence_tolerance);
  void Remove(int k);
  // x, u from the factorization (removes drift of the updates).
  void Refresh(const ConstraintSet& constraints, const Eigen::VectorXd& c);
  // Drops inequalities with u_k < -dual_tolerance, most negative first, refreshing after each.
  void DropNegativeMultipliers(const ConstraintSet& constraints, const Eigen::VectorXd& c,
                               const QpSettings& settings, int* iterations);
  DualStatus Iterate(const ConstraintSet& constraints, const Eigen::VectorXd& c, const QpSettings& settings,
                     int budget, int* iterations);
  // One Goldfarb-Idnani major iteration: make `violation.ref` active, dropping blockers.
  DualStatus AddViolated(const ConstraintSet& constraints, Violation violation, const QpSettings& settings,
                         int budget, int* iterations);

  ActiveSetFactorization factorization_;
  std::vector<ActiveConstraint> active_;
  Eigen::VectorXd x_, u_, d_, z_, r_, w_, rhs_;
  ConstraintRef blocking_;
  // Seed cache (see the top of this file).
  std::vector<std::uint64_t> key_, seed_key_;
  ActiveSetFactorization seed_factorization_;
  std::vector<ActiveConstraint> seed_active_;
};

}  // namespace overtake::qp
