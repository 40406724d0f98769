#include "formulation/sparse_qp.h"

#include <algorithm>

namespace overtake::formulation {

int SparseQp::AddRow(const std::vector<std::pair<int, double>>& terms, double lower, double upper) {
  const int row = num_rows++;
  for (const auto& [col, value] : terms)
    if (value != 0.0) rows.push_back({row, col, value});
  row_lower.push_back(lower);
  row_upper.push_back(upper);
  return row;
}

double SparseQp::Objective(const std::vector<double>& x) const {
  double value = constant;
  for (int i = 0; i < num_variables; ++i) value += linear[i] * x[i];
  for (const SparseEntry& e : hessian) {
    const double term = e.value * x[e.row] * x[e.col];
    value += e.row == e.col ? 0.5 * term : term;  // off-diagonal entries stand for both halves
  }
  return value;
}

double SparseQp::MaxViolation(const std::vector<double>& x) const {
  double worst = 0.0;
  for (int i = 0; i < num_variables; ++i) worst = std::max({worst, lower[i] - x[i], x[i] - upper[i]});
  std::vector<double> ax(num_rows, 0.0);
  for (const SparseEntry& e : rows) ax[e.row] += e.value * x[e.col];
  for (int r = 0; r < num_rows; ++r) worst = std::max({worst, row_lower[r] - ax[r], ax[r] - row_upper[r]});
  return worst;
}

}  // namespace overtake::formulation
