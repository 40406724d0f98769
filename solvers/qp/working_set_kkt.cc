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

// When refinement fails, δ is divided by 100 (down to 1e-12: below, M's entries 1/δ leave too few
// digits for the O(1) curvature of P in a double).
constexpr double kDeltaReduction = 1e-2;
constexpr double kMinDelta = 1e-12;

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
  ResizeIfNeeded(rhs_, n);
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
  PackNormals();
  ++factorizations_;
  return ldl_.Factorize();
}

bool WorkingSetKkt::Append(ConstraintRef ref) {
  active_.push_back(ref);
  if (!Covers(ref.index)) return Reset(active_);  // a new pattern: factorize once with it
  PushNormal(ref);
  ++modifications_;
  if (ldl_.UpdateDowndate(constraints_->Terms(ref.index), 1.0 / std::sqrt(delta_), true)) return true;
  return Reset(active_);
}

bool WorkingSetKkt::Remove(int k) {
  const ConstraintRef ref = active_[k];
  active_.erase(active_.begin() + k);
  EraseNormal(k);
  ++modifications_;
  if (ldl_.UpdateDowndate(constraints_->Terms(ref.index), 1.0 / std::sqrt(delta_), false)) return true;
  return Reset(active_);  // the downdate lost definiteness to rounding: start the factor afresh
}

void WorkingSetKkt::PackNormals() {
  start_.assign(1, 0);
  col_.clear();
  value_.clear();
  for (const ConstraintRef ref : active_) PushNormal(ref);
}

void WorkingSetKkt::PushNormal(ConstraintRef ref) {
  for (const RowTerm& t : constraints_->Terms(ref.index)) {
    col_.push_back(t.col);
    value_.push_back(-ref.side * t.value);
  }
  start_.push_back(static_cast<int>(col_.size()));
}

void WorkingSetKkt::EraseNormal(int k) {
  const int begin = start_[k], end = start_[k + 1], width = end - begin;
  col_.erase(col_.begin() + begin, col_.begin() + end);
  value_.erase(value_.begin() + begin, value_.begin() + end);
  start_.erase(start_.begin() + k + 1);
  for (std::size_t i = k + 1; i < start_.size(); ++i) start_[i] -= width;
}

void WorkingSetKkt::AddN(const Eigen::VectorXd& b, Eigen::VectorXd& y) const {
  const int q = size();
  for (int k = 0; k < q; ++k) {
    const double bk = b(k);
    if (bk == 0.0) continue;
    for (int i = start_[k]; i < start_[k + 1]; ++i) y(col_[i]) += value_[i] * bk;
  }
}

void WorkingSetKkt::MultiplyHessian(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  problem_->MultiplyHessian(x, y);
  if (rho_ == 0.0) return;
  if (problem_->proximal_weights.size() == 0) y += rho_ * x;
  else y += rho_ * problem_->proximal_weights.cwiseProduct(x);
}

bool WorkingSetKkt::Solve(const Eigen::VectorXd& f, const Eigen::VectorXd& g, Eigen::VectorXd& a,
                          Eigen::VectorXd& b, double tolerance, int max_steps) {
  for (;;) {
    if (Refine(f, g, a, b, tolerance, max_steps)) return true;
    // Contraction δ / (δ + σ) too slow: a nearly dependent working set (σ of the order of δ).
    // A smaller δ contracts faster, at the price of a factor with larger entries.
    if (delta_ * kDeltaReduction < kMinDelta) return false;
    delta_ *= kDeltaReduction;
    ++delta_reductions_;
    if (!Reset(active_)) return false;
  }
}

bool WorkingSetKkt::Refine(const Eigen::VectorXd& f, const Eigen::VectorXd& g, Eigen::VectorXd& a,
                           Eigen::VectorXd& b, double tolerance, int max_steps) {
  const int q = size();
  const Eigen::Index room = std::max<Eigen::Index>(q, n_);
  ResizeIfNeeded(a, n_);
  if (b.size() < q) b.resize(room);
  for (Eigen::VectorXd* v : {&residual_g_, &dual_step_})
    if (v->size() < q) v->resize(room);
  a.setZero();
  b.head(q).setZero();
  // Each block against its own data: the x block's residual, divided by P's curvature, is the error
  // in x, so it must not be scaled by the size of x (positions of hundreds of metres).
  const double scale_f = std::max(1.0, f.lpNorm<Eigen::Infinity>());
  const double scale_g = std::max(1.0, q > 0 ? g.head(q).lpNorm<Eigen::Infinity>() : 0.0);
  residual_f_ = f;
  residual_g_.head(q) = g.head(q);
  // The right-hand side of M Δa: ρf + N ρg / δ.
  rhs_ = residual_f_;
  dual_step_.head(q) = residual_g_.head(q) / delta_;
  AddN(dual_step_, rhs_);
  double previous = std::numeric_limits<double>::infinity();
  for (int step = 0; step < max_steps; ++step) {
    step_ = rhs_;
    ldl_.Solve(step_);  // Δa
    ++refinement_steps_;
    a += step_;
    // Δb = (N'Δa - ρg) / δ; then ρg <- ρg - N'Δa (= -δ Δb) and ρf <- ρf - P̂Δa - N Δb;
    // one pass over the packed normals gives N'Δa and N Δb (in product_).
    MultiplyHessian(step_, product_);
    residual_f_ -= product_;
    product_.setZero();
    for (int k = 0; k < q; ++k) {
      double t = 0.0;
      for (int i = start_[k]; i < start_[k + 1]; ++i) t += value_[i] * step_(col_[i]);
      const double db = (t - residual_g_(k)) / delta_;
      residual_g_(k) -= t;
      b(k) += db;
      for (int i = start_[k]; i < start_[k + 1]; ++i) product_(col_[i]) += value_[i] * db;
    }
    residual_f_ -= product_;
    const double residual = std::max(residual_f_.lpNorm<Eigen::Infinity>() / scale_f,
                                     q > 0 ? residual_g_.head(q).lpNorm<Eigen::Infinity>() / scale_g : 0.0);
    if (residual <= tolerance) return true;
    // Stalled at the rounding floor of a nearly dependent working set: accept what is there.
    if (residual > 0.9 * previous) return residual <= 1e3 * tolerance;
    previous = residual;
    // ρf + N ρg / δ with ρg = -δ Δb:  ρf - N Δb.
    rhs_ = residual_f_ - product_;
  }
  return false;
}

}  // namespace overtake::qp
