#include "formulation/big_m.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formulation/condensed_model.h"

namespace overtake::formulation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Label(const char* what, int p, int j) {
  return std::string(what) + "[p=" + std::to_string(p) + ",j=" + std::to_string(j) + "]";
}

}  // namespace

BigMEncoding EncodeBigM(const Instance& instance, const ReachableSet& reachable) {
  const int horizon = instance.horizon;
  BigMEncoding enc;
  enc.horizon = horizon;
  for (int p = 0; p < static_cast<int>(instance.vehicles.size()); ++p)
    for (int j = 1; j <= horizon; ++j) enc.sides.push_back({p, j});

  // The condensed model in u (columns 0..H-1 = UIndex): Σ -γ1 u(j) + γ3 (u(j) - u(j-1))²,
  // (C1) and the (C2) rows; then D and the side binaries in [0, 1], and γ2 D(j).
  const CondensedModel model = BuildCondensedModel(instance);
  enc.qp = model.qp;
  SparseQp& qp = enc.qp;
  qp.num_variables = 2 * horizon + static_cast<int>(enc.sides.size());
  qp.lower.resize(qp.num_variables, 0.0);
  qp.upper.resize(qp.num_variables, 1.0);
  qp.linear.resize(qp.num_variables, 0.0);
  enc.integer.assign(qp.num_variables, true);
  for (int j = 1; j <= horizon; ++j) {
    enc.integer[enc.UIndex(j)] = false;
    qp.linear[enc.LaneIndex(j)] += instance.weights.lane;
    enc.row_names.push_back("C2[j=" + std::to_string(j) + "]");
  }

  // (C3)/(C4) big-M rows. Σ s_coeffs·u + s_const = s(j).
  const double s_const = model.position_constant;
  for (int k = 0; k < static_cast<int>(enc.sides.size()); ++k) {
    const auto [p, j] = enc.sides[k];
    const Vehicle& veh = instance.vehicles[p];
    const bool oncoming = veh.lane == kOncomingLane;
    const double f = oncoming ? instance.EgoSpeedFactor() : 0.0;  // factor of u(j) in c
    const double c0 = instance.Clearance(p, j);
    const double gap = veh.s[j] - s_const;  // ŝ - s = gap - Σ s_coeffs·u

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

    // behind row: -Σ s_coeffs·u - f u(j) + N z + N' (±D) >= c0 - gap - lane_const.
    std::vector<std::pair<int, double>> behind;
    model.AppendPositionTerms(j, -1.0, &behind);
    behind.push_back({enc.UIndex(j), -f});
    behind.push_back({side_col, n_behind});
    behind.push_back({lane_col, lane_sign * n_behind});
    qp.AddRow(behind, c0 - gap - lane_const_behind, kInf);
    enc.row_names.push_back(Label(oncoming ? "C4.behind" : "C3.behind", p, j));

    // ahead row: Σ s_coeffs·u - f u(j) - N z + N' (±D) >= c0 + gap - N - lane_const.
    std::vector<std::pair<int, double>> ahead;
    model.AppendPositionTerms(j, 1.0, &ahead);
    ahead.push_back({enc.UIndex(j), -f});
    ahead.push_back({side_col, -n_ahead});
    ahead.push_back({lane_col, lane_sign * n_ahead});
    qp.AddRow(ahead, c0 + gap - n_ahead - lane_const_ahead, kInf);
    enc.row_names.push_back(Label(oncoming ? "C4.ahead" : "C3.ahead", p, j));
  }
  return enc;
}

}  // namespace overtake::formulation
