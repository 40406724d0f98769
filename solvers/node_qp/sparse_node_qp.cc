#include "solvers/node_qp/sparse_node_qp.h"

#include <limits>

namespace overtake::solvers {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using formulation::StateModel;
}  // namespace

SparseNodeQp::SparseNodeQp(const formulation::Instance& instance, int extra_rows,
                           const qp::SparseQpSettings& settings)
    : NodeQp(instance), instance_(instance), rows_(extra_rows), solver_(settings) {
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
  rows_[r] = {j, ego_speed_coeff, lower, upper, true};
  SetPositionRowBounds(r, lower, upper);
}

void SparseNodeQp::ClearRow(int r) {
  rows_[r].set = false;
  problem_.rows[Row(r)].clear();
  problem_.row_lower(Row(r)) = -kInf;
  problem_.row_upper(Row(r)) = kInf;
}

void SparseNodeQp::SetPositionRowBounds(int r, double lower, double upper) {
  rows_[r].lower = lower;
  rows_[r].upper = upper;
  problem_.row_lower(Row(r)) = lower;
  problem_.row_upper(Row(r)) = upper;
}

void SparseNodeQp::SetPositionCosts(const std::vector<double>& weight) {
  for (int j = 1; j <= horizon(); ++j) problem_.q(StateModel::PositionColumn(j)) = weight[j];
  costs_ = weight;
}

void SparseNodeQp::ClearPositionCosts() {
  costs_.clear();
  for (int j = 1; j <= horizon(); ++j) problem_.q(StateModel::PositionColumn(j)) = 0.0;
}

const NodeQpResult& SparseNodeQp::SolveOnDensePath() {
  ++dense_fallbacks_;
  const int horizon = this->horizon();
  const int extra = static_cast<int>(rows_.size());
  if (dense_ == nullptr) dense_ = std::make_unique<DenseNodeQp>(instance_, extra);
  for (int r = 0; r < extra; ++r) {
    if (rows_[r].set) dense_->SetPositionRow(r, rows_[r].j, rows_[r].coeff, rows_[r].lower, rows_[r].upper);
    else dense_->ClearRow(r);
  }
  if (costs_.empty()) dense_->ClearPositionCosts();
  else dense_->SetPositionCosts(costs_);
  const NodeQpResult& d = dense_->Solve(nullptr);
  result_.status = d.status;
  result_.message = d.message;
  result_.x = d.x;
  result_.objective = d.objective;
  result_.iterations = d.iterations;
  // Dense layout: bounds of u(1..H); rows (C2) 0..H-1, then the extra rows. Here: bounds of
  // (s(j), u(j)); rows dynamics 0..H-1 (equalities: never part of a warm start), (C2) H..2H-1,
  // then the extra rows.
  qp::WorkingSet& ws = result_.working_set;
  ws.bounds.assign(problem_.num_variables(), 0);
  ws.rows.assign(problem_.num_rows(), 0);
  if (d.working_set.bounds.size() == static_cast<std::size_t>(horizon)) {
    for (int j = 1; j <= horizon; ++j) ws.bounds[StateModel::SpeedColumn(j)] = d.working_set.bounds[j - 1];
    for (int r = 0; r < horizon + extra; ++r) ws.rows[horizon + r] = d.working_set.rows[r];
  }
  return result_;
}

const NodeQpResult& SparseNodeQp::Solve(const qp::WorkingSet* warm_start) {
  const qp::QpResult& r = solver_.Solve(problem_, warm_start);
  if (r.status == qp::QpStatus::kNumericalError) return SolveOnDensePath();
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
