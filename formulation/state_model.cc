#include "formulation/state_model.h"

#include <limits>

#include "formulation/condensed_model.h"

namespace overtake::formulation {

StateModel BuildStateModel(const Instance& instance) {
  const CondensedModel condensed = BuildCondensedModel(instance);
  const int horizon = condensed.horizon;
  const double half_step = instance.dt / 2.0;
  StateModel model;
  model.horizon = horizon;
  SparseQp& qp = model.qp;
  qp.num_variables = 2 * horizon;
  qp.constant = condensed.qp.constant;
  qp.linear.assign(2 * horizon, 0.0);
  qp.lower.assign(2 * horizon, -std::numeric_limits<double>::infinity());
  qp.upper.assign(2 * horizon, std::numeric_limits<double>::infinity());
  // Condensed column i is u(i+1).
  auto speed = [](int i) { return StateModel::SpeedColumn(i + 1); };
  for (int i = 0; i < horizon; ++i) {
    qp.linear[speed(i)] = condensed.qp.linear[i];
    qp.lower[speed(i)] = condensed.qp.lower[i];
    qp.upper[speed(i)] = condensed.qp.upper[i];
  }
  for (const SparseEntry& e : condensed.qp.hessian) qp.hessian.push_back({speed(e.row), speed(e.col), e.value});
  // Dynamics: s(j) - s(j-1) - Ts/2 (u(j) + u(j-1)) = 0.
  for (int j = 1; j <= horizon; ++j) {
    std::vector<std::pair<int, double>> terms{{StateModel::PositionColumn(j), 1.0},
                                              {StateModel::SpeedColumn(j), -half_step}};
    double rhs = 0.0;
    if (j == 1) {
      rhs = instance.ego.s + half_step * instance.ego.v;
    } else {
      terms.push_back({StateModel::PositionColumn(j - 1), -1.0});
      terms.push_back({StateModel::SpeedColumn(j - 1), -half_step});
    }
    qp.AddRow(terms, rhs, rhs);
  }
  // (C2), the condensed rows 0..H-1 with their columns renamed.
  std::vector<std::vector<std::pair<int, double>>> rate(horizon);
  for (const SparseEntry& e : condensed.qp.rows) rate[e.row].push_back({speed(e.col), e.value});
  for (int r = 0; r < horizon; ++r) qp.AddRow(rate[r], condensed.qp.row_lower[r], condensed.qp.row_upper[r]);
  return model;
}

}  // namespace overtake::formulation
