// The dense path of node_qp.h: the condensed QP (condensed_qp.h) and the dense active-set
// solver. Position costs go into q through s(j) = s_const + α_j·u:
//   q += Σ_j w_j α_j,  objective += Σ_j w_j s_const.
#pragma once

#include "solvers/condensed/condensed_qp.h"
#include "solvers/node_qp/node_qp.h"
#include "solvers/qp/active_set_solver.h"

namespace overtake::solvers {

class DenseNodeQp final : public NodeQp {
 public:
  DenseNodeQp(const formulation::Instance& instance, int extra_rows);

  QpPath path() const override { return QpPath::kDense; }
  void SetPositionRow(int r, int j, double ego_speed_coeff, double lower, double upper) override {
    model_.SetPositionRow(model_.FirstExtraRow() + r, j, ego_speed_coeff, lower, upper);
  }
  void ClearRow(int r) override { model_.ClearRow(model_.FirstExtraRow() + r); }
  void SetPositionRowBounds(int r, double lower, double upper) override {
    model_.SetPositionRowBounds(model_.FirstExtraRow() + r, lower, upper);
  }
  void SetPositionCosts(const std::vector<double>& weight) override;
  void ClearPositionCosts() override;
  const NodeQpResult& Solve(const qp::WorkingSet* warm_start) override;

 private:
  CondensedQp model_;
  qp::ActiveSetSolver solver_;
  Eigen::VectorXd base_q_;
  double cost_offset_ = 0.0;  // Σ_j w_j s_const
  NodeQpResult result_;
};

}  // namespace overtake::solvers
