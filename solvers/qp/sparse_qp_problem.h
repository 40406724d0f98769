// A convex QP with sparse data, for the sparse active-set solver (sparse_active_set_solver.h):
//   minimize 1/2 x'Px + q'x  s.t.  row_lower <= A x <= row_upper,  lower <= x <= upper,
// the same problem as QpProblem (±infinity for an absent bound, a row with both bounds infinite
// is switched off, lower == upper is an equality), with P as upper-triangle triplets and A as
// one short list of terms per row, so that a caller can rewrite a row in O(its nonzeros).
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "formulation/sparse_qp.h"
#include "solvers/qp/qp_problem.h"

namespace overtake::qp {

struct RowTerm {
  int col = 0;
  double value = 0.0;
};

struct SparseQpProblem {
  std::vector<formulation::SparseEntry> hessian;  // P's upper triangle (row <= col); duplicates add up
  Eigen::VectorXd q;                               // n
  std::vector<std::vector<RowTerm>> rows;          // A, row by row (a column at most once per row)
  Eigen::VectorXd row_lower, row_upper;            // m each
  Eigen::VectorXd lower, upper;                    // n each
  // Per column, the weight of the proximal term rho/2 Σ_j d_j (x_j - x_k,j)^2 used when P is singular
  // (empty: 1 on every column). Columns that equalities fix (the state model's positions) may get 0,
  // so that the proximal iterates are those of the problem without them.
  Eigen::VectorXd proximal_weights;

  int num_variables() const { return static_cast<int>(q.size()); }
  int num_rows() const { return static_cast<int>(rows.size()); }
  // Sizes agree, indices are in range, data finite, no bound NaN.
  bool IsWellFormed(std::string* why) const;
  // y = P x.
  void MultiplyHessian(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  double RowDot(int r, const Eigen::VectorXd& x) const;
  // 1/2 x'Px + q'x.
  double Objective(const Eigen::VectorXd& x) const;
  double MaxDiagonal() const;  // max(0, max P_ii)
  double ProximalWeight(int j) const { return proximal_weights.size() == 0 ? 1.0 : proximal_weights(j); }
};

// The SparseQp (constant dropped) with its rows as term lists (duplicates within a row added).
SparseQpProblem SparseFromTriplets(const formulation::SparseQp& sparse);
// The same problem with dense P and A (tests compare the two solvers on it).
QpProblem DenseCopy(const SparseQpProblem& problem);

}  // namespace overtake::qp
