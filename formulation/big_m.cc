#include "formulation/big_m.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overtake::formulation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

class RowBuilder {
 public:
  explicit RowBuilder(BigMEncoding* enc) : enc_(enc) {}
  // Adds the row lower <= Σ coeffs·x <= upper.
  void Add(std::string name, const std::vector<std::pair<int, double>>& coeffs, double lower,
           double upper) {
    SparseQp& qp = enc_->qp;
    const int row = qp.num_rows++;
    for (auto [col, value] : coeffs)
      if (value != 0.0) qp.rows.push_back({row, col, value});
    qp.row_lower.push_back(lower);
    qp.row_upper.push_back(upper);
    enc_->row_names.push_back(std::move(name));
  }

 private:
  BigMEncoding* enc_;
};

std::string Label(const char* what, int p, int j) {
  return std::string(what) + "[p=" + std::to_string(p) + ",j=" + std::to_string(j) + "]";
}

}  // namespace

BigMEncoding EncodeBigM(const Instance& instance, const ReachableSet& reachable) {
  const int horizon = instance.horizon;
  const double ts = instance.dt;
  const Limits& lim = instance.limits;
  BigMEncoding enc;
  enc.horizon = horizon;
  for (int p = 0; p < static_cast<int>(instance.vehicles.size()); ++p)
    for (int j = 1; j <= horizon; ++j) enc.sides.push_back({p, j});
  SparseQp& qp = enc.qp;
  qp.num_variables = 2 * horizon + static_cast<int>(enc.sides.size());
  qp.lower.assign(qp.num_variables, 0.0);
  qp.upper.assign(qp.num_variables, 1.0);
  enc.integer.assign(qp.num_variables, true);
  qp.linear.assign(qp.num_variables, 0.0);
  for (int j = 1; j <= horizon; ++j) {
    qp.upper[enc.UIndex(j)] = lim.v_max;  // (C1)
    enc.integer[enc.UIndex(j)] = false;
  }

  // Objective: Σ -γ1 u(j) + γ2 D(j) + γ3 (u(j) - u(j-1))², u(0) = v0 constant.
  const Weights& w = instance.weights;
  const double v0 = instance.ego.v;
  for (int j = 1; j <= horizon; ++j) {
    qp.linear[enc.UIndex(j)] -= w.speed;
    qp.linear[enc.LaneIndex(j)] += w.lane;
    // γ3 (u_j - u_{j-1})² contributes 2γ3 to P_jj and P_{j-1,j-1}, -2γ3 to P_{j-1,j}.
    qp.hessian.push_back({enc.UIndex(j), enc.UIndex(j), 2.0 * w.smooth});
    if (j == 1) {
      qp.linear[enc.UIndex(1)] -= 2.0 * w.smooth * v0;
      qp.constant += w.smooth * v0 * v0;
    } else {
      qp.hessian.push_back({enc.UIndex(j - 1), enc.UIndex(j - 1), 2.0 * w.smooth});
      qp.hessian.push_back({enc.UIndex(j - 1), enc.UIndex(j), -2.0 * w.smooth});
    }
  }

  RowBuilder rows(&enc);
  // (C2): A_min Ts <= u(j) - u(j-1) <= A_max Ts.
  for (int j = 1; j <= horizon; ++j) {
    std::vector<std::pair<int, double>> coeffs{{enc.UIndex(j), 1.0}};
    double shift = 0.0;
    if (j == 1) shift = v0;
    else coeffs.push_back({enc.UIndex(j - 1), -1.0});
    rows.Add("C2[j=" + std::to_string(j) + "]", coeffs, lim.a_min * ts + shift,
             lim.a_max * ts + shift);
  }

  // (C3)/(C4) big-M rows. Σ coeffs·u + s_const = s(j).
  const double s_const = instance.ego.s + ts * v0 / 2.0;
  for (int k = 0; k < static_cast<int>(enc.sides.size()); ++k) {
    const auto [p, j] = enc.sides[k];
    const Vehicle& veh = instance.vehicles[p];
    const bool oncoming = veh.lane == kOncomingLane;
    const double f = oncoming ? instance.EgoSpeedFactor() : 0.0;  // factor of u(j) in c
    const double c0 = instance.Clearance(p, j);
    const double gap = veh.s[j] - s_const;  // ŝ - s = gap - Σ coeffs·u
    std::vector<std::pair<int, double>> s_coeffs;
    for (int i = 1; i <= j; ++i) s_coeffs.push_back({enc.UIndex(i), i < j ? ts : ts / 2.0});

    // behind: ŝ - s - c0 - f u(j) >= 0; smallest at the fastest profile.
    const double behind_min = veh.s[j] - reachable.s_max[j] - c0 - f * reachable.v_max[j];
    // ahead: s - ŝ - c0 - f u(j) >= 0; smallest at the slowest profile (f u(j) at most f v_max).
    const double ahead_min = reachable.s_min[j] - veh.s[j] - c0 - f * reachable.v_max[j];
    const double n_behind = std::max(0.0, -behind_min);
    const double n_ahead = std::max(0.0, -ahead_min);
    const int lane_col = enc.LaneIndex(j);
    const int side_col = enc.SideIndex(k);
    // g = D (own lane) enters as +N' D; g = 1 - D (oncoming) as N' - N' D.
    const double lane_sign = oncoming ? -1.0 : 1.0;
    const double lane_const_behind = oncoming ? n_behind : 0.0;
    const double lane_const_ahead = oncoming ? n_ahead : 0.0;

    // behind row: -Σ coeffs·u - f u(j) + N z + N' (±D) >= c0 - gap - lane_const.
    std::vector<std::pair<int, double>> behind;
    for (auto [col, a] : s_coeffs) behind.push_back({col, -a});
    behind.push_back({enc.UIndex(j), -f});
    behind.push_back({side_col, n_behind});
    behind.push_back({lane_col, lane_sign * n_behind});
    rows.Add(Label(oncoming ? "C4.behind" : "C3.behind", p, j), behind,
             c0 - gap - lane_const_behind, kInf);

    // ahead row: Σ coeffs·u - f u(j) - N z + N' (±D) >= c0 + gap - N - lane_const.
    std::vector<std::pair<int, double>> ahead;
    for (auto [col, a] : s_coeffs) ahead.push_back({col, a});
    ahead.push_back({enc.UIndex(j), -f});
    ahead.push_back({side_col, -n_ahead});
    ahead.push_back({lane_col, lane_sign * n_ahead});
    rows.Add(Label(oncoming ? "C4.ahead" : "C3.ahead", p, j), ahead,
             c0 + gap - n_ahead - lane_const_ahead, kInf);
  }
  return enc;
}

}  // namespace overtake::formulation
