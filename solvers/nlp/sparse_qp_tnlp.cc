#include "solvers/nlp/sparse_qp_tnlp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

namespace overtake::nlp {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt reads any bound beyond ±1e19 (its nlp_{lower,upper}_bound_inf) as absent.
constexpr double kIpoptInfinity = 2e19;

double ToIpoptBound(double bound) { return std::clamp(bound, -kIpoptInfinity, kIpoptInfinity); }

double SecondsNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Sorts triplets by (row, col) and sums duplicates; `lower_triangle` mirrors (r, c) to (max, min).
MergedTriplets Merge(const std::vector<formulation::SparseEntry>& entries, bool lower_triangle) {
  std::vector<formulation::SparseEntry> sorted = entries;
  if (lower_triangle) {
    for (auto& e : sorted) {
      if (e.row < e.col) std::swap(e.row, e.col);
    }
  }
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    return a.row != b.row ? a.row < b.row : a.col < b.col;
  });
  MergedTriplets merged;
  for (const auto& e : sorted) {
    if (!merged.rows.empty() && merged.rows.back() == e.row && merged.cols.back() == e.col) {
      merged.values.back() += e.value;
    } else {
      merged.rows.push_back(e.row);
      merged.cols.push_back(e.col);
      merged.values.push_back(e.value);
    }
  }
  return merged;
}

}  // namespace

SparseQpTnlp::SparseQpTnlp(const formulation::SparseQp& qp, double max_wall_time, IpoptQpResult* result)
    : qp_(qp),
      max_wall_time_(max_wall_time),
      result_(result),
      jacobian_(Merge(qp.rows, /*lower_triangle=*/false)),
      hessian_(Merge(qp.hessian, /*lower_triangle=*/true)),
      start_time_(SecondsNow()) {}

bool SparseQpTnlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                                IndexStyleEnum& index_style) {
  n = qp_.num_variables;
  m = qp_.num_rows;
  nnz_jac_g = static_cast<Index>(jacobian_.values.size());
  nnz_h_lag = static_cast<Index>(hessian_.values.size());
  index_style = C_STYLE;
  return true;
}

bool SparseQpTnlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) {
  for (Index i = 0; i < n; ++i) {
    x_l[i] = ToIpoptBound(qp_.lower[i]);
    x_u[i] = ToIpoptBound(qp_.upper[i]);
  }
  for (Index r = 0; r < m; ++r) {
    g_l[r] = ToIpoptBound(qp_.row_lower[r]);
    g_u[r] = ToIpoptBound(qp_.row_upper[r]);
  }
  return true;
}

bool SparseQpTnlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                                      bool init_lambda, Number*) {
  if (init_z || init_lambda || !init_x) return false;
  // The origin moved into the variable bounds; Ipopt pushes it further inside itself.
  for (Index i = 0; i < n; ++i) x[i] = std::clamp(0.0, qp_.lower[i], std::max(qp_.lower[i], qp_.upper[i]));
  return true;
}

bool SparseQpTnlp::eval_f(Index n, const Number* x, bool, Number& obj_value) {
  obj_value = qp_.constant;
  for (Index i = 0; i < n; ++i) obj_value += qp_.linear[i] * x[i];
  for (const auto& e : qp_.hessian) {
    const double term = e.value * x[e.row] * x[e.col];
    obj_value += e.row == e.col ? 0.5 * term : term;
  }
  return true;
}

bool SparseQpTnlp::eval_grad_f(Index n, const Number* x, bool, Number* grad_f) {
  std::copy(qp_.linear.begin(), qp_.linear.begin() + n, grad_f);
  for (const auto& e : qp_.hessian) {
    grad_f[e.row] += e.value * x[e.col];
    if (e.row != e.col) grad_f[e.col] += e.value * x[e.row];
  }
  return true;
}

bool SparseQpTnlp::eval_g(Index, const Number* x, bool, Index m, Number* g) {
  std::fill(g, g + m, 0.0);
  for (std::size_t k = 0; k < jacobian_.values.size(); ++k) g[jacobian_.rows[k]] += jacobian_.values[k] * x[jacobian_.cols[k]];
  return true;
}

bool SparseQpTnlp::eval_jac_g(Index, const Number*, bool, Index, Index nele_jac, Index* iRow, Index* jCol,
                              Number* values) {
  if (values == nullptr) {
    std::copy(jacobian_.rows.begin(), jacobian_.rows.begin() + nele_jac, iRow);
    std::copy(jacobian_.cols.begin(), jacobian_.cols.begin() + nele_jac, jCol);
  } else {
    std::copy(jacobian_.values.begin(), jacobian_.values.begin() + nele_jac, values);
  }
  return true;
}

bool SparseQpTnlp::eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool,
                          Index nele_hess, Index* iRow, Index* jCol, Number* values) {
  if (values == nullptr) {
    std::copy(hessian_.rows.begin(), hessian_.rows.begin() + nele_hess, iRow);
    std::copy(hessian_.cols.begin(), hessian_.cols.begin() + nele_hess, jCol);
  } else {
    // Constraints are linear: the Lagrangian's Hessian is obj_factor * P.
    for (Index k = 0; k < nele_hess; ++k) values[k] = obj_factor * hessian_.values[k];
  }
  return true;
}

bool SparseQpTnlp::intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number, Number,
                                         Number, Number, Number, Index, const Ipopt::IpoptData*,
                                         Ipopt::IpoptCalculatedQuantities*) {
  result_->iterations = iter;
  wall_time_exceeded_ = SecondsNow() - start_time_ > max_wall_time_;
  return !wall_time_exceeded_;
}

void SparseQpTnlp::finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                                     const Number* z_U, Index m, const Number*, const Number* lambda,
                                     Number obj_value, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  result_->x.assign(x, x + n);
  result_->row_duals.assign(lambda, lambda + m);
  result_->bound_duals.resize(n);
  for (Index i = 0; i < n; ++i) result_->bound_duals[i] = z_U[i] - z_L[i];
  result_->objective = obj_value;
}

}  // namespace overtake::nlp
