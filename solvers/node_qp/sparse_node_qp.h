// The sparse path of node_qp.h: the state model (formulation/state_model.h, columns
// (s(j), u(j)) per step, dynamics as equality rows) with the extra position rows after its
// rows, solved by the sparse active-set solver (CHOLMOD). A position row is the two-term row
// s(j) + c u(j) (no prefix sum), a position cost the linear term w_j on column s(j).
#pragma once

#include "formulation/state_model.h"
#include "solvers/node_qp/node_qp.h"
#include "solvers/qp/sparse_active_set_solver.h"
#include "solvers/qp/sparse_qp_problem.h"

namespace overtake::solvers {

class SparseNodeQp final : public NodeQp {
 public:
  SparseNodeQp(const formulation::Instance& instance, int extra_rows);

  QpPath path() const override { return QpPath::kSparse; }
  void SetPositionRow(int r, int j, double ego_speed_coeff, double lower, double upper) override;
  void ClearRow(int r) override;
  void SetPositionRowBounds(int r, double lower, double upper) override;
  void SetPositionCosts(const std::vector<double>& weight) override;
  void ClearPositionCosts() override;
  const NodeQpResult& Solve(const qp::WorkingSet* warm_start) override;

  const qp::SparseQpProblem& problem() const { return problem_; }
  const qp::SparseActiveSetSolver& solver() const { return solver_; }

 private:
  int Row(int r) const { return first_extra_row_ + r; }

  qp::SparseQpProblem problem_;
  int first_extra_row_ = 0;
  qp::SparseActiveSetSolver solver_;
  NodeQpResult result_;
};

}  // namespace overtake::solvers
