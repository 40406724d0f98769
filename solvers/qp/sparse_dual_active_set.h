// The Goldfarb-Idnani dual active-set iterations of dual_active_set.h, with the working set's
// linear algebra done by WorkingSetKkt (a CHOLMOD factor updated on every change) instead of
// the dense J = L^{-T}Q, R. Same invariant (x minimizes the objective on the working set as
// equalities, multipliers u >= 0 on its inequalities), same choices (most violated constraint,
// ratio test, drop of the blocking constraint), same certificate of infeasibility. The two
// directions come from one KKT system instead of J:
//   [P N; N' 0] [z; r] = [n_p; 0]:  z is the primal step (the P-projection of P^{-1} n_p onto
//   null(N') when P is definite), r the dual step N^+ n_p, n_p'z = z'Pz the curvature along z;
// n_p depends on the working set when its part outside their span, n_p - N r = P z, is <=
// dependence_tolerance |n_p|_2 (or q = n). The equality-constrained minimizer and its
// multipliers come from [P N; N' 0] [x; -u] = [-c; b].
// Warm start: the equalities and `warm` go into one fresh factorization (O(n b^2) for a band,
// not q updates); when that set turns out dependent and inconsistent (refinement fails), the
// constraints are put in one at a time with the dependence test, as the dense solver does.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "solvers/qp/dual_active_set.h"
#include "solvers/qp/qp_settings.h"
#include "solvers/qp/sparse_constraint_set.h"
#include "solvers/qp/working_set_kkt.h"

namespace overtake::qp {

class SparseDualActiveSet {
 public:
  // Starts from the problem's equalities and then `warm` in the working set. `iterations`
  // counts adds + drops, capped by `budget`. `kkt` must be prepared for the problem.
  DualStatus Solve(const SparseConstraintSet& constraints, WorkingSetKkt& kkt, const Eigen::VectorXd& c,
                   std::span<const ConstraintRef> warm, const SparseQpSettings& settings, int budget,
                   int* iterations);
  // Same, but keeps the working set and factor of the previous call (only c changed).
  DualStatus Resolve(const SparseConstraintSet& constraints, WorkingSetKkt& kkt, const Eigen::VectorXd& c,
                     const SparseQpSettings& settings, int budget, int* iterations);

  const Eigen::VectorXd& x() const { return x_; }
  int size() const { return static_cast<int>(equality_.size()); }
  bool is_equality(int k) const { return equality_[k]; }
  double multiplier(int k) const { return u_(k); }

 private:
  bool Seed(const SparseConstraintSet& constraints, WorkingSetKkt& kkt, const Eigen::VectorXd& c,
            std::span<const ConstraintRef> warm, const SparseQpSettings& settings);
  // Appends ref unless it depends on the working set; false if dependent (or the factor failed).
  bool TryAppend(const SparseConstraintSet& constraints, WorkingSetKkt& kkt, ConstraintRef ref, bool equality,
                 const SparseQpSettings& settings);
  // z, r for the normal of `ref`; false when the refinement failed. Sets dependent_.
  bool Directions(const SparseConstraintSet& constraints, WorkingSetKkt& kkt, ConstraintRef ref,
                  const SparseQpSettings& settings);
  bool Remove(WorkingSetKkt& kkt, int k);
  bool Refresh(const SparseConstraintSet& constraints, WorkingSetKkt& kkt, const Eigen::VectorXd& c,
               const SparseQpSettings& settings);
  bool DropNegativeMultipliers(const SparseConstraintSet& constraints, WorkingSetKkt& kkt,
                               const Eigen::VectorXd& c, const SparseQpSettings& settings, int* iterations);
  DualStatus Iterate(const SparseConstraintSet& constraints, WorkingSetKkt& kkt, const Eigen::VectorXd& c,
                     const SparseQpSettings& settings, int budget, int* iterations);
  DualStatus AddViolated(const SparseConstraintSet& constraints, WorkingSetKkt& kkt, Violation violation,
                         const SparseQpSettings& settings, int budget, int* iterations);

  std::vector<bool> equality_;  // per working-set entry
  std::vector<ConstraintRef> seed_;
  Eigen::VectorXd x_, u_, z_, r_, rhs_, f_, w_, y_, curvature_;
  bool dependent_ = false;
  bool inconsistent_ = false;  // Seed: a dependent equality contradicts the others
  double null_part_ = 0.0;
};

}  // namespace overtake::qp
