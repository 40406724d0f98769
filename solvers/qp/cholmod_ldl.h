// A symmetric positive definite matrix M of fixed sparsity pattern and its CHOLMOD factor
// M = L D L' (simplicial LDL', natural order: the caller orders the columns so that the pattern
// is a narrow band and there is no fill to reduce), changed after factorization by rank-one
// updates and downdates  M <- M ± c c'  (cholmod_updown: O(nnz of the columns of L on the path
// of c's first row in the elimination tree), O(n b) for bandwidth b) instead of refactorizing.
// Solves are written here on L's columns (no allocation, no permutation).
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "solvers/qp/sparse_qp_problem.h"

struct cholmod_common_struct;
struct cholmod_factor_struct;
struct cholmod_sparse_struct;

namespace overtake::qp {

class CholmodLdl {
 public:
  CholmodLdl();
  ~CholmodLdl();
  CholmodLdl(const CholmodLdl&) = delete;
  CholmodLdl& operator=(const CholmodLdl&) = delete;

  // The upper-triangle pattern, as the rows i <= j of each column j (the diagonal is always
  // included); runs CHOLMOD's symbolic analysis. Values are reset to 0.
  void SetPattern(int n, const std::vector<std::vector<int>>& upper_rows);
  int dimension() const { return n_; }
  // True when (i, j) (either order) is in the pattern.
  bool Contains(int i, int j) const;

  // Assembly of M: SetZero, then Add any entry of the pattern (either triangle; added once).
  void SetZero();
  void Add(int i, int j, double value);
  // Numeric factorization of the assembled M; false when CHOLMOD fails or a pivot D_jj <= 0.
  bool Factorize();
  // M <- M + sign scale^2 c c' for the sparse vector c (terms in any order, columns distinct);
  // false when CHOLMOD fails (a downdate that would leave M indefinite).
  bool UpdateDowndate(std::span<const RowTerm> c, double scale, bool update);
  // Smallest pivot D_jj of the current factor.
  double MinPivot() const;
  // x <- M^{-1} x with the current factor.
  void Solve(Eigen::VectorXd& x) const;

 private:
  int n_ = 0;
  cholmod_common_struct* common_ = nullptr;
  cholmod_sparse_struct* matrix_ = nullptr;   // M's upper triangle, packed and sorted
  cholmod_factor_struct* factor_ = nullptr;
  cholmod_sparse_struct* column_ = nullptr;   // n x 1 workspace for the update vector
  std::vector<RowTerm> sorted_;                // c sorted by row
};

}  // namespace overtake::qp
