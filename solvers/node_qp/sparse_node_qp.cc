#include "solvers/node_qp/sparse_node_qp.h"

#include <limits>

namespace overtake::solvers {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using formulation::StateModel;
}  // namespace

SparseNodeQp::SparseNodeQp(const formulation::Instance& instance, int extra_rows) : NodeQp(instance) {
  formulation::StateModel model = formulation::BuildStateModel(instance);
  first_extra_row_ = model.qp.num_rows;
  for (int r = 0; r < extra_rows; ++r) model.qp.AddRow({}, -kInf, kInf);
  problem_ = qp::SparseFromTriplets(model.qp);
  // The proximal term on the speeds alone: the dense path's iterates (the dynamics fix s).
  problem_.proximal_weights = Eigen::VectorXd::Zero(2 * instance.horizon);
  for (int j = 1; j <= instance.horizon; ++j) problem_.proximal_weights(StateModel::SpeedColumn(j)) = 1.0;
}

void SparseNodeQp::SetPositionRow(int r, int j, double ego_speed_coeff, double lower, double upper) {
  std::vector<qp::RowTerm>& row = problem_.rows[Row(r)];
  row.clear();
  row.push_back({StateModel::PositionColumn(j), 1.0});
  if (ego_speed_coeff != 0.0) row.push_back({StateModel::SpeedColumn(j), ego_speed_coeff});
  SetPositionRowBounds(r, lower, upper);
}

void SparseNodeQp::ClearRow(int r) {
  problem_.rows[Row(r)].clear();
  problem_.row_lower(Row(r)) = -kInf;
  problem_.row_upper(Row(r)) = kInf;
}

void SparseNodeQp::SetPositionRowBounds(int r, double lower, double upper) {
  problem_.row_lower(Row(r)) = lower;
  problem_.row_upper(Row(r)) = upper;
}

void SparseNodeQp::SetPositionCosts(const std::vector<double>& weight) {
  for (int j = 1; j <= horizon(); ++j) problem_.q(StateModel::PositionColumn(j)) = weight[j];
}

void SparseNodeQp::ClearPositionCosts() {
  for (int j = 1; j <= horizon(); ++j) problem_.q(StateModel::PositionColumn(j)) = 0.0;
}

const NodeQpResult& SparseNodeQp::Solve(const qp::WorkingSet* warm_start) {
  const qp::QpResult& r = solver_.Solve(problem_, warm_start);
  result_.status = r.status;
  result_.message = r.message;
  result_.x.resize(horizon());
  if (r.x.size() == 2 * horizon())
    for (int j = 1; j <= horizon(); ++j) result_.x(j - 1) = r.x(StateModel::SpeedColumn(j));
  result_.objective = r.objective;
  result_.working_set = r.working_set;
  result_.iterations = r.iterations;
  return result_;
}

}  // namespace overtake::solvers
