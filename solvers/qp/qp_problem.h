// A dense convex QP:
//   minimize 1/2 x'Px + q'x  s.t.  row_lower <= A x <= row_upper,  lower <= x <= upper,
// with ±infinity for an absent bound. A row with both bounds infinite is ignored, so a caller
// can keep a fixed-size problem and switch rows on by giving them finite bounds.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

#include "formulation/sparse_qp.h"

namespace overtake::qp {

struct QpProblem {
  Eigen::MatrixXd P;  // n x n, symmetric positive semidefinite (the solver reads its lower triangle)
  Eigen::VectorXd q;  // n
  Eigen::MatrixXd A;  // m x n
  Eigen::VectorXd row_lower, row_upper;  // m each, -inf / +inf when absent
  Eigen::VectorXd lower, upper;          // n each, -inf / +inf when absent

  int num_variables() const { return static_cast<int>(q.size()); }
  int num_rows() const { return static_cast<int>(A.rows()); }
  // Sizes agree and no bound is NaN (an infeasible pair lower > upper is valid input).
  bool IsWellFormed(std::string* why) const;
  // 1/2 x'Px + q'x.
  double Objective(const Eigen::VectorXd& x) const;
};

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A row with lower = -inf and upper = +inf constrains nothing and costs nothing.
inline bool IsSwitchedOff(double lower, double upper) { return lower == -kInfinity && upper == kInfinity; }

// Dense copy of a sparse QP (the symmetric P from its upper triangle; duplicates add up).
// SparseQp::constant is dropped: add it to the objective yourself.
QpProblem FromSparse(const formulation::SparseQp& sparse);

}  // namespace overtake::qp
