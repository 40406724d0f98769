// The sparse path of node_qp.h: the state model (formulation/state_model.h, columns
// (s(j), u(j)) per step, dynamics as equality rows) with the extra position rows after its
// rows, solved by the sparse active-set solver (CHOLMOD). A position row is the two-term row
// s(j) + c u(j) (no prefix sum), a position cost the linear term w_j on column s(j).
//
// Fallback: a node QP whose KKT refinement fails (kNumericalError: a working set so nearly
// dependent that even delta = 1e-12 contracts too slowly; seen at H = 160, Ts = 0.0625 s, on 11
// of 130 scenes) is solved again, cold, on the dense path with the rows and costs replayed; its
// working set is translated to this path's layout, so that the children warm-start as usual.
#pragma once

#include <memory>

#include "formulation/instance.h"
#include "formulation/state_model.h"
#include "solvers/node_qp/dense_node_qp.h"
#include "solvers/node_qp/node_qp.h"
#include "solvers/qp/sparse_active_set_solver.h"
#include "solvers/qp/sparse_qp_problem.h"

namespace overtake::solvers {

class SparseNodeQp final : public NodeQp {
 public:
  SparseNodeQp(const formulation::Instance& instance, int extra_rows, const qp::SparseQpSettings& settings = {});

  QpPath path() const override { return QpPath::kSparse; }
  void SetPositionRow(int r, int j, double ego_speed_coeff, double lower, double upper) override;
  void ClearRow(int r) override;
  void SetPositionRowBounds(int r, double lower, double upper) override;
  void SetPositionCosts(const std::vector<double>& weight) override;
  void ClearPositionCosts() override;
  const NodeQpResult& Solve(const qp::WorkingSet* warm_start) override;

  const qp::SparseQpProblem& problem() const { return problem_; }
  const qp::SparseActiveSetSolver& solver() const { return solver_; }
  // Node QPs solved again on the dense path (see the top of this file).
  int dense_fallbacks() const { return dense_fallbacks_; }

 private:
  struct RowState {
    int j = 1;
    double coeff = 0.0, lower = 0.0, upper = 0.0;
    bool set = false;
  };
  int Row(int r) const { return first_extra_row_ + r; }
  const NodeQpResult& SolveOnDensePath();

  const formulation::Instance& instance_;
  std::vector<RowState> rows_;
  std::vector<double> costs_;  // empty: none
  std::unique_ptr<DenseNodeQp> dense_;
  int dense_fallbacks_ = 0;
  qp::SparseQpProblem problem_;
  int first_extra_row_ = 0;
  qp::SparseActiveSetSolver solver_;
  NodeQpResult result_;
};

}  // namespace overtake::solvers
