#include "formulation/condensed_model.h"

namespace overtake::formulation {

void CondensedModel::AppendPositionTerms(int j, double scale, std::vector<std::pair<int, double>>* terms) const {
  for (int i = 1; i <= j; ++i) terms->push_back({i - 1, scale * PositionCoefficient(j, i)});
}

CondensedModel BuildCondensedModel(const Instance& instance) {
  const int horizon = instance.horizon;
  const double ts = instance.dt;
  const double v0 = instance.ego.v;
  const Weights& w = instance.weights;
  const Limits& lim = instance.limits;
  CondensedModel model;
  model.horizon = horizon;
  model.dt = ts;
  model.position_constant = instance.ego.s + ts * v0 / 2.0;
  SparseQp& qp = model.qp;
  qp.num_variables = horizon;
  qp.linear.assign(horizon, -w.speed);
  qp.lower.assign(horizon, 0.0);             // (C1)
  qp.upper.assign(horizon, lim.v_max);
  for (int j = 1; j <= horizon; ++j) {
    // γ3 (u(j) - u(j-1))²: 2γ3 on the diagonal of both, -2γ3 off it; u(0) = v0 is data.
    qp.hessian.push_back({j - 1, j - 1, 2.0 * w.smooth});
    if (j == 1) {
      qp.linear[0] -= 2.0 * w.smooth * v0;
      qp.constant += w.smooth * v0 * v0;
    } else {
      qp.hessian.push_back({j - 2, j - 2, 2.0 * w.smooth});
      qp.hessian.push_back({j - 2, j - 1, -2.0 * w.smooth});
    }
  }
  // (C2): A_min Ts <= u(j) - u(j-1) <= A_max Ts.
  for (int j = 1; j <= horizon; ++j) {
    const double shift = j == 1 ? v0 : 0.0;
    std::vector<std::pair<int, double>> terms{{j - 1, 1.0}};
    if (j > 1) terms.push_back({j - 2, -1.0});
    qp.AddRow(terms, lim.a_min * ts + shift, lim.a_max * ts + shift);
  }
  return model;
}

}  // namespace overtake::formulation
