// A convex QP in sparse triplet form, solver-neutral:
//   minimize 1/2 x'Px + q'x + constant  s.t.  row_lower <= A x <= row_upper,  lower <= x <= upper
// (±infinity allowed in every bound). The big-M encoding is one of these plus integrality.
#pragma once

#include <utility>
#include <vector>

namespace overtake::formulation {

struct SparseEntry {
  int row = 0;
  int col = 0;
  double value = 0.0;
};

struct SparseQp {
  int num_variables = 0;
  int num_rows = 0;
  std::vector<SparseEntry> hessian;  // P's upper triangle (row <= col); duplicates add up
  std::vector<double> linear;        // q, num_variables values
  double constant = 0.0;
  std::vector<SparseEntry> rows;     // A, duplicates add up
  std::vector<double> row_lower, row_upper;
  std::vector<double> lower, upper;  // variable bounds

  // Appends the row lower <= Σ coeff·x(col) <= upper over `terms` (col, coeff), zero
  // coefficients left out; returns its index.
  int AddRow(const std::vector<std::pair<int, double>>& terms, double lower, double upper);

  double Objective(const std::vector<double>& x) const;
  // Largest violation of a variable bound or row at x (0 when x satisfies all).
  double MaxViolation(const std::vector<double>& x) const;
};

}  // namespace overtake::formulation
