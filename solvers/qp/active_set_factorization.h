// The Goldfarb-Idnani factorization of a working set with normals N (n x q):
//   J = L^{-T} Q  (P = L L', Q orthogonal),   J'N = [R; 0],  R upper triangular (q x q).
// J1 = J(:, 0..q-1) spans the range of P^{-1}N, J2 = J(:, q..n-1) its P-orthogonal complement:
//   J2 J2' is the reduced inverse Hessian, and R^{-1} J1' the pseudo-inverse of N in the P-metric.
// Adding or dropping a normal updates J and R with Givens rotations in O(n (n - q)) and
// O(n (q - k)) instead of refactorizing.
#pragma once

#include <Eigen/Core>

namespace overtake::qp {

class ActiveSetFactorization {
 public:
  // Sizes the workspaces (allocates only when n grows).
  void Reserve(int n);
  // Empty working set: J = J0 = L^{-T}.
  void Reset(const Eigen::MatrixXd& J0);

  int size() const { return q_; }
  int dimension() const { return n_; }
  const Eigen::MatrixXd& J() const { return J_; }

  // Appends the normal n with d = J'n (overwritten): rotations zero d(q+1..n-1) into d(q),
  // the same rotations applied to J's columns; R(:, q) = d(0..q).
  void Append(Eigen::VectorXd& d);
  // Removes the k-th normal (0-based): R loses column k and is made triangular again by
  // rotations of rows (k, k+1), ..., applied to J's columns as well.
  void Remove(int k);

  // r(0..q-1) = R^{-1} d(0..q-1): the change of the active multipliers per unit step along n.
  void SolveR(const Eigen::VectorXd& d, Eigen::VectorXd& r) const;
  // z = J2 d(q..n-1) = J2 J2' n: the primal step direction.
  void NullSpaceStep(const Eigen::VectorXd& d, Eigen::VectorXd& z) const;
  // Minimizer of 1/2 x'Px + c'x subject to N'x = b (the working set as equalities), and its multipliers
  // u with Px + c = N u. With x = J y (so that x'Px = y'y) and w = J'c:
  //   y1 = R^{-T} b,  y2 = -w2,  u = R^{-1} (y1 + w1).  `w` is a workspace.
  void EqualityConstrainedSolution(const Eigen::VectorXd& c, const Eigen::VectorXd& b, Eigen::VectorXd& w,
                                   Eigen::VectorXd& x, Eigen::VectorXd& u) const;

 private:
  // v(0..q-1) <- R^{-1} v(0..q-1) and R^{-T} v(0..q-1) (the rest of v is untouched).
  void SolveUpper(Eigen::VectorXd& v) const;
  void SolveUpperTransposed(Eigen::VectorXd& v) const;

  int n_ = 0;
  int q_ = 0;
  Eigen::MatrixXd J_;
  Eigen::MatrixXd R_;  // top-left q x q used
};

}  // namespace overtake::qp
