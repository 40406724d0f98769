#include "solvers/qp/active_set_factorization.h"

#include <Eigen/Jacobi>
#include <cassert>

namespace overtake::qp {

void ActiveSetFactorization::Reserve(int n) {
  n_ = n;
  if (J_.rows() != n) {
    J_.resize(n, n);
    R_.resize(n, n);
  }
  q_ = 0;
}

void ActiveSetFactorization::Reset(const Eigen::MatrixXd& J0) {
  assert(J0.rows() == n_ && J0.cols() == n_);
  J_ = J0;
  q_ = 0;
}

void ActiveSetFactorization::Append(Eigen::VectorXd& d) {
  assert(q_ < n_);
  Eigen::JacobiRotation<double> rotation;
  for (int i = n_ - 1; i > q_; --i) {
    if (d(i) == 0.0) continue;
    // G'(d(i-1), d(i)) = (rho, 0); J <- J G keeps d = J'n.
    rotation.makeGivens(d(i - 1), d(i), &d(i - 1));
    d(i) = 0.0;
    J_.applyOnTheRight(i - 1, i, rotation);
  }
  R_.col(q_).head(q_ + 1) = d.head(q_ + 1);
  ++q_;
}

void ActiveSetFactorization::Remove(int k) {
  assert(k >= 0 && k < q_);
  for (int j = k; j + 1 < q_; ++j) R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
  --q_;
  // Columns k..q-1 now have one subdiagonal entry R(j+1, j): rotate rows (j, j+1) to remove it.
  Eigen::JacobiRotation<double> rotation;
  for (int j = k; j < q_; ++j) {
    rotation.makeGivens(R_(j, j), R_(j + 1, j), &R_(j, j));
    R_(j + 1, j) = 0.0;
    if (j + 1 < q_) {
      auto right = R_.block(j, j + 1, 2, q_ - j - 1);
      right.applyOnTheLeft(0, 1, rotation.adjoint());
    }
    J_.applyOnTheRight(j, j + 1, rotation);
  }
}

void ActiveSetFactorization::SolveUpper(Eigen::VectorXd& v) const {
  // Back substitution by columns: v_j = v_j / R_jj, then v(0..j-1) -= v_j R(0..j-1, j)
  // (contiguous columns; at q <= ~100 this beats the blocked general solver).
  double* out = v.data();
  for (int j = q_ - 1; j >= 0; --j) {
    const double* column = R_.data() + static_cast<Eigen::Index>(j) * R_.rows();
    const double vj = out[j] / column[j];
    out[j] = vj;
    for (int i = 0; i < j; ++i) out[i] -= vj * column[i];
  }
}

void ActiveSetFactorization::SolveUpperTransposed(Eigen::VectorXd& v) const {
  // Forward substitution: v_j = (v_j - R(0..j-1, j)' v(0..j-1)) / R_jj.
  for (int j = 0; j < q_; ++j) v(j) = (v(j) - R_.col(j).head(j).dot(v.head(j))) / R_(j, j);
}

void ActiveSetFactorization::SolveR(const Eigen::VectorXd& d, Eigen::VectorXd& r) const {
  r.head(q_) = d.head(q_);
  SolveUpper(r);
}

void ActiveSetFactorization::NullSpaceStep(const Eigen::VectorXd& d, Eigen::VectorXd& z) const {
  z.noalias() = J_.rightCols(n_ - q_) * d.tail(n_ - q_);
}

void ActiveSetFactorization::EqualityConstrainedSolution(const Eigen::VectorXd& c, const Eigen::VectorXd& b,
                                                         Eigen::VectorXd& w, Eigen::VectorXd& x,
                                                         Eigen::VectorXd& u) const {
  w.noalias() = J_.transpose() * c;
  // w(0..q-1) <- y1 = R^{-T} b; w(q..) <- y2 = -w2; x = J y.
  u.head(q_) = w.head(q_);  // keep w1 for the multipliers
  w.head(q_) = b.head(q_);
  SolveUpperTransposed(w);
  w.tail(n_ - q_) = -w.tail(n_ - q_);
  x.noalias() = J_ * w;
  u.head(q_) += w.head(q_);
  SolveUpper(u);
}

}  // namespace overtake::qp
