#include "solvers/qp/working_set_kkt.h"

#include <algorithm>
#include <cmath>

namespace overtake::qp {
namespace {

bool SamePattern(const std::vector<formulation::SparseEntry>& a, const std::vector<formulation::SparseEntry>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].row != b[k].row || a[k].col != b[k].col) return false;
  return true;
}

template <typename T>
void ResizeIfNeeded(T& v, Eigen::Index size) {
  if (v.size() != size) v.resize(size);
}

}  // namespace

void WorkingSetKkt::Prepare(const SparseQpProblem& problem, const SparseConstraintSet& constraints, double rho,
                            double delta) {
  problem_ = &problem;
  constraints_ = &constraints;
  rho_ = rho;
  delta_ = delta;
  const int n = problem.num_variables();
  ResizeIfNeeded(residual_f_, n);
  ResizeIfNeeded(step_, n);
  ResizeIfNeeded(product_, n);
  if (n != n_ || !SamePattern(problem.hessian, analyzed_hessian_)) {
    n_ = n;
    active_.clear();
    Reanalyze();
  }
}

bool WorkingSetKkt::Covers(int c) const {
  const std::vector<RowTerm>& terms = constraints_->Terms(c);
  for (std::size_t a = 0; a < terms.size(); ++a)
    for (std::size_t b = a + 1; b < terms.size(); ++b)
      if (!ldl_.Contains(terms[a].col, terms[b].col)) return false;
  return true;
}

void WorkingSetKkt::Reanalyze() {
  std::vector<std::vector<int>> upper(n_);
  auto add = [&](int i, int j) {
    if (i > j) std::swap(i, j);
    upper[j].push_back(i);
  };
  if (ldl_.dimension() == n_) {  // keep what was there (rows seen before tend to come back)
    for (int j = 0; j < n_; ++j)
      for (int i = 0; i <= j; ++i)
        if (ldl_.Contains(i, j)) add(i, j);
  }
  for (const formulation::SparseEntry& e : problem_->hessian) add(e.row, e.col);
  for (const int r : constraints_->live_rows()) {
    const std::vector<RowTerm>& terms = problem_->rows[r];
    for (std::size_t a = 0; a < terms.size(); ++a)
      for (std::size_t b = a + 1; b < terms.size(); ++b) add(terms[a].col, terms[b].col);
  }
  for (const ConstraintRef ref : active_) {
    const std::vector<RowTerm>& terms = constraints_->Terms(ref.index);
    for (std::size_t a = 0; a < terms.size(); ++a)
      for (std::size_t b = a + 1; b < terms.size(); ++b) add(terms[a].col, terms[b].col);
  }
  ldl_.SetPattern(n_, upper);
  analyzed_hessian_ = problem_->hessian;
}

void WorkingSetKkt::AddOuterProduct(int c, double scale) {
  const std::vector<RowTerm>& terms = constraints_->Terms(c);
  for (std::size_t a = 0; a < terms.size(); ++a) {
    ldl_.Add(terms[a].col, terms[a].col, scale * terms[a].value * terms[a].value);
    for (std::size_t b = a + 1; b < terms.size(); ++b) ldl_.Add(terms[a].col, terms[b].col, scale * terms[a].value * terms[b].value);
  }
}

bool WorkingSetKkt::Reset(std::span<const ConstraintRef> active) {
  if (active.data() != active_.data()) active_.assign(active.begin(), active.end());
  bool covered = true;
  for (const ConstraintRef ref : active_) covered = covered && Covers(ref.index);
  if (!covered) Reanalyze();
  ldl_.SetZero();
  for (const formulation::SparseEntry& e : problem_->hessian) ldl_.Add(e.row, e.col, e.value);
  if (rho_ != 0.0)
    for (int j = 0; j < n_; ++j) ldl_.Add(j, j, rho_ * problem_->ProximalWeight(j));
  // n n' = a a' (the side's sign squares away).
  for (const ConstraintRef ref : active_) AddOuterProduct(ref.index, 1.0 / delta_);
  ++factorizations_;
  return ldl_.Factorize();
}

bool WorkingSetKkt::Append(ConstraintRef ref) {
  active_.push_back(ref);
  if (!Covers(ref.index)) return Reset(active_);  // a new pattern: factorize once with it
  ++modifications_;
  if (ldl_.UpdateDowndate(constraints_->Terms(ref.index), 1.0 / std::sqrt(delta_), true)) return true;
  return Reset(active_);
}

bool WorkingSetKkt::Remove(int k) {
  const ConstraintRef ref = active_[k];
  active_.erase(active_.begin() + k);
  ++modifications_;
  if (ldl_.UpdateDowndate(constraints_->Terms(ref.index), 1.0 / std::sqrt(delta_), false)) return true;
  return Reset(active_);  // the downdate lost definiteness to rounding: start the factor afresh
}

void WorkingSetKkt::MultiplyHessian(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  problem_->MultiplyHessian(x, y);
  if (rho_ == 0.0) return;
  if (problem_->proximal_weights.size() == 0) y += rho_ * x;
  else y += rho_ * problem_->proximal_weights.cwiseProduct(x);
}

bool WorkingSetKkt::Solve(const Eigen::VectorXd& f, const Eigen::VectorXd& g, Eigen::VectorXd& a,
                          Eigen::VectorXd& b, double tolerance, int max_steps) {
  const int q = size();
  ResizeIfNeeded(a, n_);
  if (b.size() < q) b.resize(std::max<Eigen::Index>(q, n_));
  if (residual_g_.size() < q) residual_g_.resize(std::max<Eigen::Index>(q, n_));
  a.setZero();
  b.head(q).setZero();
  residual_f_ = f;
  residual_g_.head(q) = g.head(q);
  // Each block against its own data: the x block's residual, divided by P's curvature, is the error
  // in x, so it must not be scaled by the size of x (positions of hundreds of metres).
  const double scale_f = std::max(1.0, f.lpNorm<Eigen::Infinity>());
  const double scale_g = std::max(1.0, q > 0 ? g.head(q).lpNorm<Eigen::Infinity>() : 0.0);
  double previous = std::numeric_limits<double>::infinity();
  for (int step = 0; step < max_steps; ++step) {
    // M Δa = ρf + N ρg / δ,  Δb = (N'Δa - ρg) / δ.
    step_ = residual_f_;
    for (int k = 0; k < q; ++k) constraints_->AddNormal(active_[k], residual_g_(k) / delta_, step_);
    ldl_.Solve(step_);
    ++refinement_steps_;
    a += step_;
    for (int k = 0; k < q; ++k) b(k) += (constraints_->NormalDot(active_[k], step_) - residual_g_(k)) / delta_;
    // Residuals of K itself.
    MultiplyHessian(a, product_);
    residual_f_ = f - product_;
    for (int k = 0; k < q; ++k) constraints_->AddNormal(active_[k], -b(k), residual_f_);
    for (int k = 0; k < q; ++k) residual_g_(k) = g(k) - constraints_->NormalDot(active_[k], a);
    const double residual = std::max(residual_f_.lpNorm<Eigen::Infinity>() / scale_f,
                                     q > 0 ? residual_g_.head(q).lpNorm<Eigen::Infinity>() / scale_g : 0.0);
    if (residual <= tolerance) return true;
    // Stalled at the rounding floor of a nearly dependent working set: accept what is there.
    if (residual > 0.5 * previous) return residual <= 1e3 * tolerance;
    previous = residual;
  }
  return false;
}

}  // namespace overtake::qp
