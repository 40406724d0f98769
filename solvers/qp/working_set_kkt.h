// The KKT matrix of a working set with normals N = [n_1 .. n_q] (columns),
//   K = [P̂ N; N' 0],  P̂ = P + rho D  (D: the problem's proximal weights, I by default),
// held as the CHOLMOD factor of its regularization's Schur complement
//   M = P̂ + N N' / δ   (K_δ = [P̂ N; N' -δI] eliminated onto the x block),
// which is positive definite whenever P̂ is positive definite on null(N_E') for the equalities E
// kept in N. A constraint entering the working set is the rank-one update M += n n'/δ and one
// leaving it the downdate M -= n n'/δ (cholmod_updown): O(n b) for bandwidth b, no refactorization.
//
// Systems with K itself are solved exactly by iterative refinement with K_δ: with residuals
// (ρf, ρg) = (f - P̂a - N b, g - N'a), the correction solves K_δ [Δa; Δb] = [ρf; ρg], i.e.
//   M Δa = ρf + N ρg / δ,   Δb = (N'Δa - ρg) / δ.
// It is the proximal method of multipliers on the equality-constrained QP and converges for any
// δ > 0 (factor δ / (δ + σ) per step on a dual mode σ of the working set), to the exact solution
// of a consistent K, so δ changes the number of steps, never the answer.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "solvers/qp/cholmod_ldl.h"
#include "solvers/qp/constraint_set.h"
#include "solvers/qp/sparse_constraint_set.h"
#include "solvers/qp/sparse_qp_problem.h"

namespace overtake::qp {

class WorkingSetKkt {
 public:
  // Binds the problem (P, the rows' terms), rho and δ for the following calls. The pattern of M
  // covers P, the diagonal and n n' of every live constraint; it is analyzed again only when the
  // size changes or P leaves it (rows that leave it later are caught by Append and Reset).
  void Prepare(const SparseQpProblem& problem, const SparseConstraintSet& constraints, double rho, double delta);

  // M for the working set `active`, factorized afresh (O(n b^2) for a band); false on failure.
  bool Reset(std::span<const ConstraintRef> active);
  // M += n n'/δ for `ref`, appended last; false when the factor broke down.
  bool Append(ConstraintRef ref);
  // M -= n_k n_k'/δ, the k-th (0-based) removed; false when the factor broke down.
  bool Remove(int k);

  int size() const { return static_cast<int>(active_.size()); }
  // Smallest pivot D_jj of the factor of M.
  double min_pivot() const { return ldl_.MinPivot(); }
  ConstraintRef active(int k) const { return active_[k]; }

  // [P̂ N; N' 0] [a; b] = [f; g] (a: n; b and g: their first q = size() entries, b grown if shorter)
  // by refinement. When the residual is still above the tolerance after max_steps, or stalls well
  // above it, δ is divided by 100 and the factor rebuilt (a nearly dependent working set contracts
  // at δ / (δ + σ)); false when that fails down to δ = 1e-12 (a dependent, inconsistent set).
  bool Solve(const Eigen::VectorXd& f, const Eigen::VectorXd& g, Eigen::VectorXd& a, Eigen::VectorXd& b,
             double tolerance, int max_steps);

  // y = P̂ x.
  void MultiplyHessian(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;

  // δ in use: the one given to Prepare, or smaller after a refinement that contracted too slowly.
  double delta() const { return delta_; }
  // Counters since construction: refinement steps (factor solves), factorizations, updates/downdates,
  // reductions of δ.
  long long refinement_steps() const { return refinement_steps_; }
  long long factorizations() const { return factorizations_; }
  long long modifications() const { return modifications_; }
  long long delta_reductions() const { return delta_reductions_; }

 private:
  // True when n n' of constraint c lies in the analyzed pattern.
  bool Covers(int c) const;
  // Re-analyzes with the current pattern plus n n' of every live constraint and of P.
  void Reanalyze();
  void AddOuterProduct(int c, double scale);
  // One run of refinement steps with the current δ.
  bool Refine(const Eigen::VectorXd& f, const Eigen::VectorXd& g, Eigen::VectorXd& a, Eigen::VectorXd& b,
              double tolerance, int max_steps);
  // The normals of the working set, packed: n_k has entries (col_[i], value_[i]) for
  // start_[k] <= i < start_[k+1] (the side's sign applied), so that N'a and N b are one pass.
  void PackNormals();
  void PushNormal(ConstraintRef ref);
  void EraseNormal(int k);
  // y += N b(0..q-1).
  void AddN(const Eigen::VectorXd& b, Eigen::VectorXd& y) const;

  const SparseQpProblem* problem_ = nullptr;
  const SparseConstraintSet* constraints_ = nullptr;
  double rho_ = 0.0, delta_ = 1.0;
  int n_ = -1;
  std::vector<formulation::SparseEntry> analyzed_hessian_;  // P's pattern at the last analysis
  CholmodLdl ldl_;
  std::vector<ConstraintRef> active_;
  std::vector<int> start_{0}, col_;
  std::vector<double> value_;
  Eigen::VectorXd residual_f_, residual_g_, step_, product_, dual_step_, rhs_;
  long long refinement_steps_ = 0, factorizations_ = 0, modifications_ = 0, delta_reductions_ = 0;
};

}  // namespace overtake::qp
