// Ipopt::TNLP view of a formulation::SparseQp: f = 1/2 x'Px + q'x + c, g = Ax, exact constant
// derivatives (Jacobian A, Hessian of the Lagrangian obj_factor * P). Internal to overtake_nlp.
#pragma once

#include <coin/IpTNLP.hpp>

#include <vector>

#include "formulation/sparse_qp.h"
#include "solvers/nlp/ipopt_qp.h"

namespace overtake::nlp {

// Triplets with duplicates summed, sorted by (row, col).
struct MergedTriplets {
  std::vector<Ipopt::Index> rows, cols;
  std::vector<double> values;
};

class SparseQpTnlp : public Ipopt::TNLP {
 public:
  // `qp` must outlive this object; `result` receives the solution in finalize_solution.
  SparseQpTnlp(const formulation::SparseQp& qp, double max_wall_time, IpoptQpResult* result);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g,
                         const Ipopt::Number* lambda, Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  bool wall_time_exceeded() const { return wall_time_exceeded_; }

 private:
  const formulation::SparseQp& qp_;
  const double max_wall_time_;
  IpoptQpResult* const result_;
  MergedTriplets jacobian_;  // A
  MergedTriplets hessian_;   // P's lower triangle (Ipopt's convention), from SparseQp's upper triangle
  double start_time_ = 0.0;  // s, steady clock, at construction
  bool wall_time_exceeded_ = false;
};

}  // namespace overtake::nlp
