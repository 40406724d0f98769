#include "solvers/node_qp/dense_node_qp.h"

namespace overtake::solvers {

DenseNodeQp::DenseNodeQp(const formulation::Instance& instance, int extra_rows)
    : NodeQp(instance), model_(instance, extra_rows), base_q_(model_.problem().q) {}

void DenseNodeQp::SetPositionCosts(const std::vector<double>& weight) {
  // α_j has Ts for u(i), i < j, and Ts/2 for u(j): q(m) += Ts (Σ_{j > m} w_j + w_m / 2).
  Eigen::VectorXd& q = model_.mutable_problem().q;
  const double dt = positions_.dt;
  double suffix = 0.0;
  cost_offset_ = 0.0;
  for (int m = horizon(); m >= 1; --m) {
    q(m - 1) = base_q_(m - 1) + dt * (suffix + weight[m] / 2.0);
    suffix += weight[m];
    cost_offset_ += weight[m] * model_.PositionConstant();
  }
}

void DenseNodeQp::ClearPositionCosts() {
  model_.mutable_problem().q = base_q_;
  cost_offset_ = 0.0;
}

const NodeQpResult& DenseNodeQp::Solve(const qp::WorkingSet* warm_start) {
  const qp::QpResult& r = solver_.Solve(model_.problem(), warm_start);
  result_.status = r.status;
  result_.message = r.message;
  result_.x = r.x;
  result_.objective = r.objective + cost_offset_;
  result_.working_set = r.working_set;
  result_.iterations = r.iterations;
  return result_;
}

}  // namespace overtake::solvers
