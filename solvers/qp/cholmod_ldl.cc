#include "solvers/qp/cholmod_ldl.h"

#include <cholmod.h>

#include <algorithm>
#include <cassert>
#include <limits>
#include <stdexcept>

namespace overtake::qp {

CholmodLdl::CholmodLdl() : common_(new cholmod_common) {
  cholmod_start(common_);
  common_->print = 0;
  common_->nmethods = 1;
  common_->method[0].ordering = CHOLMOD_NATURAL;
  common_->postorder = false;
  common_->supernodal = CHOLMOD_SIMPLICIAL;
  common_->final_ll = false;  // keep L D L': cholmod_updown works on it
}

CholmodLdl::~CholmodLdl() {
  cholmod_free_factor(&factor_, common_);
  cholmod_free_sparse(&matrix_, common_);
  cholmod_free_sparse(&column_, common_);
  cholmod_finish(common_);
  delete common_;
}

void CholmodLdl::SetPattern(int n, const std::vector<std::vector<int>>& upper_rows) {
  cholmod_free_factor(&factor_, common_);
  cholmod_free_sparse(&matrix_, common_);
  cholmod_free_sparse(&column_, common_);
  n_ = n;
  std::size_t nnz = 0;
  std::vector<std::vector<int>> columns(n);
  for (int j = 0; j < n; ++j) {
    columns[j] = j < static_cast<int>(upper_rows.size()) ? upper_rows[j] : std::vector<int>{};
    columns[j].push_back(j);
    std::sort(columns[j].begin(), columns[j].end());
    columns[j].erase(std::unique(columns[j].begin(), columns[j].end()), columns[j].end());
    nnz += columns[j].size();
  }
  matrix_ = cholmod_allocate_sparse(n, n, nnz, /*sorted=*/true, /*packed=*/true, /*stype=*/1, CHOLMOD_REAL, common_);
  column_ = cholmod_allocate_sparse(n, 1, std::max(n, 1), true, true, 0, CHOLMOD_REAL, common_);
  if (matrix_ == nullptr || column_ == nullptr) throw std::bad_alloc();
  auto* p = static_cast<int*>(matrix_->p);
  auto* i = static_cast<int*>(matrix_->i);
  int k = 0;
  for (int j = 0; j < n; ++j) {
    p[j] = k;
    for (const int row : columns[j]) i[k++] = row;
  }
  p[n] = k;
  SetZero();
  factor_ = cholmod_analyze(matrix_, common_);
  if (factor_ == nullptr) throw std::runtime_error("cholmod_analyze failed");
}

bool CholmodLdl::Contains(int i, int j) const {
  if (i > j) std::swap(i, j);
  const auto* p = static_cast<const int*>(matrix_->p);
  const auto* rows = static_cast<const int*>(matrix_->i);
  return std::binary_search(rows + p[j], rows + p[j + 1], i);
}

void CholmodLdl::SetZero() {
  auto* x = static_cast<double*>(matrix_->x);
  std::fill(x, x + static_cast<int*>(matrix_->p)[n_], 0.0);
}

void CholmodLdl::Add(int i, int j, double value) {
  if (i > j) std::swap(i, j);
  const auto* p = static_cast<const int*>(matrix_->p);
  const auto* rows = static_cast<const int*>(matrix_->i);
  const int* at = std::lower_bound(rows + p[j], rows + p[j + 1], i);
  assert(at != rows + p[j + 1] && *at == i);
  static_cast<double*>(matrix_->x)[at - rows] += value;
}

bool CholmodLdl::Factorize() {
  if (!cholmod_factorize(matrix_, factor_, common_) || common_->status != CHOLMOD_OK) return false;
  return MinPivot() > 0.0;
}

bool CholmodLdl::UpdateDowndate(std::span<const RowTerm> c, double scale, bool update) {
  sorted_.assign(c.begin(), c.end());
  std::sort(sorted_.begin(), sorted_.end(), [](const RowTerm& a, const RowTerm& b) { return a.col < b.col; });
  auto* p = static_cast<int*>(column_->p);
  auto* i = static_cast<int*>(column_->i);
  auto* x = static_cast<double*>(column_->x);
  int k = 0;
  for (const RowTerm& t : sorted_) {
    if (t.value == 0.0) continue;
    i[k] = t.col;
    x[k] = scale * t.value;
    ++k;
  }
  p[0] = 0;
  p[1] = k;
  if (k == 0) return true;
  return cholmod_updown(update, column_, factor_, common_) && common_->status == CHOLMOD_OK && MinPivot() > 0.0;
}

double CholmodLdl::MinPivot() const {
  const auto* p = static_cast<const int*>(factor_->p);
  const auto* x = static_cast<const double*>(factor_->x);
  double least = std::numeric_limits<double>::infinity();
  for (int j = 0; j < n_; ++j) least = std::min(least, x[p[j]]);
  return least;
}

void CholmodLdl::Solve(Eigen::VectorXd& v) const {
  // L D L' with the diagonal D_jj first in each column of L and L's strict lower part below it.
  const auto* p = static_cast<const int*>(factor_->p);
  const auto* nz = static_cast<const int*>(factor_->nz);
  const auto* rows = static_cast<const int*>(factor_->i);
  const auto* x = static_cast<const double*>(factor_->x);
  double* b = v.data();
  for (int j = 0; j < n_; ++j) {  // L y = b
    const double bj = b[j];
    if (bj == 0.0) continue;
    for (int k = p[j] + 1; k < p[j] + nz[j]; ++k) b[rows[k]] -= x[k] * bj;
  }
  for (int j = 0; j < n_; ++j) b[j] /= x[p[j]];  // D w = y
  for (int j = n_ - 1; j >= 0; --j) {            // L' v = w
    double bj = b[j];
    for (int k = p[j] + 1; k < p[j] + nz[j]; ++k) bj -= x[k] * b[rows[k]];
    b[j] = bj;
  }
}

}  // namespace overtake::qp
