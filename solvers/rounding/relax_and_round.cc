#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "formulation/plan.h"
#include "solvers/qp/dual_bound.h"
#include "solvers/rounding/pipeline_steps.h"

namespace overtake::rounding {
namespace {

using formulation::Instance;
using formulation::kOncomingLane;
using formulation::kOwnLane;

bool AllFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double a) { return std::isfinite(a); });
}

// Replaces the per-step sides of every maximal run of steps in p's lane by one side: the
// step-0 side when the run starts at step 1 in the ego's initial lane, else the run's first.
void MakeRunsConsistent(const Instance& instance, const std::vector<int>& lane, Sides& sides) {
  const int horizon = instance.horizon;
  for (int p = 0; p < static_cast<int>(instance.vehicles.size()); ++p) {
    const auto& veh = instance.vehicles[p];
    const signed char initial = instance.ego.s > veh.s[0] ? 1 : -1;
    signed char run_side = 0;
    for (int j = 1; j <= horizon; ++j) {
      if (lane[j - 1] != veh.lane) {
        run_side = 0;
        continue;
      }
      if (run_side == 0) run_side = (j == 1 && instance.ego.lane == veh.lane) ? initial : sides[p][j - 1];
      sides[p][j - 1] = run_side;
    }
  }
}

// The relaxation without its vacuous disjunction pairs, and the way back to the full layout.
//
// A pair's row whose big-M constant N is 0 holds at every reachable profile (N = max(0, -min of
// the row's left side over the reachable set), formulation/big_m.h), and its partner row then
// holds at every reachable profile too with the side binary at the side of that row (z = 0,
// behind, when the behind row is the one with N = 0; z = 1, ahead, otherwise): the pair
// constrains no (u, D) that (C1)-(C2) allow. Without the pair and its binary the relaxation has
// the same (u, D) feasible set and minimum, and a third to two thirds fewer rows on the dense
// sets. A multiplier of 0 on every dropped row and binary keeps the weak-duality bound of the
// full problem rigorous.
struct Reduction {
  formulation::SparseQp qp;            // the reduced relaxation, u and D columns first as in the full one
  std::vector<int> full_column;        // full index of each reduced variable
  std::vector<int> full_row;           // full index of each reduced row
  std::vector<double> full_x;          // full point with the dropped binaries at their side
};

bool EndsWith(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

Reduction DropVacuousPairs(const formulation::BigMEncoding& full) {
  const formulation::SparseQp& qp = full.qp;
  const int horizon = full.horizon;
  const int pairs = static_cast<int>(full.sides.size());
  Reduction out;
  out.full_x.assign(qp.num_variables, 0.0);
  // Rows H + 2k (behind) and H + 2k + 1 (ahead) belong to side k (EncodeBigM's order); any
  // other layout is solved as it is.
  std::vector<bool> drop(pairs, false);
  bool layout = qp.num_rows == horizon + 2 * pairs && static_cast<int>(full.row_names.size()) == qp.num_rows;
  for (int k = 0; layout && k < pairs; ++k) {
    const std::string where = "[p=" + std::to_string(full.sides[k].vehicle) + ",j=" + std::to_string(full.sides[k].step) + "]";
    layout = EndsWith(full.row_names[horizon + 2 * k], ".behind" + where) &&
             EndsWith(full.row_names[horizon + 2 * k + 1], ".ahead" + where);
  }
  if (layout) {
    std::vector<double> z_coefficient(qp.num_rows, 0.0);
    for (const formulation::SparseEntry& e : qp.rows)
      if (e.col >= full.SideIndex(0)) z_coefficient[e.row] += e.value;
    for (int k = 0; k < pairs; ++k) {
      const bool behind_holds = z_coefficient[horizon + 2 * k] == 0.0;
      const bool ahead_holds = z_coefficient[horizon + 2 * k + 1] == 0.0;
      drop[k] = behind_holds || ahead_holds;
      if (drop[k]) out.full_x[full.SideIndex(k)] = behind_holds ? 0.0 : 1.0;
    }
  }
  std::vector<int> column(qp.num_variables, -1), row(qp.num_rows, -1);
  for (int i = 0; i < qp.num_variables; ++i) {
    const int k = i - full.SideIndex(0);
    if (k >= 0 && k < pairs && drop[k]) continue;
    column[i] = static_cast<int>(out.full_column.size());
    out.full_column.push_back(i);
  }
  for (int r = 0; r < qp.num_rows; ++r) {
    const int k = (r - horizon) / 2;
    if (r >= horizon && k < pairs && drop[k]) continue;
    row[r] = static_cast<int>(out.full_row.size());
    out.full_row.push_back(r);
  }
  formulation::SparseQp& rqp = out.qp;
  rqp.num_variables = static_cast<int>(out.full_column.size());
  rqp.num_rows = static_cast<int>(out.full_row.size());
  rqp.constant = qp.constant;
  for (int i : out.full_column) {
    rqp.linear.push_back(qp.linear[i]);
    rqp.lower.push_back(qp.lower[i]);
    rqp.upper.push_back(qp.upper[i]);
  }
  for (int r : out.full_row) {
    rqp.row_lower.push_back(qp.row_lower[r]);
    rqp.row_upper.push_back(qp.row_upper[r]);
  }
  for (const formulation::SparseEntry& e : qp.hessian)
    if (column[e.row] >= 0 && column[e.col] >= 0) rqp.hessian.push_back({column[e.row], column[e.col], e.value});
  for (const formulation::SparseEntry& e : qp.rows)
    if (row[e.row] >= 0 && column[e.col] >= 0) rqp.rows.push_back({row[e.row], column[e.col], e.value});
  return out;
}

// The engine's result on the reduced relaxation in the full layout: dropped binaries at their
// side, zero multipliers on what was dropped.
RelaxationResult Expand(const Reduction& reduction, const formulation::SparseQp& full, RelaxationResult r) {
  const auto expand = [](const std::vector<double>& reduced, const std::vector<int>& index, std::vector<double> out) {
    for (std::size_t i = 0; i < index.size(); ++i) out[index[i]] = reduced[i];
    return out;
  };
  if (r.x.size() == reduction.full_column.size()) {
    r.x = expand(r.x, reduction.full_column, reduction.full_x);
    if (std::all_of(r.x.begin(), r.x.end(), [](double v) { return std::isfinite(v); })) r.objective = full.Objective(r.x);
  } else {
    r.x.clear();
  }
  if (r.bound_duals.size() == reduction.full_column.size())
    r.bound_duals = expand(r.bound_duals, reduction.full_column, std::vector<double>(full.num_variables, 0.0));
  else
    r.bound_duals.clear();
  if (r.row_duals.size() == reduction.full_row.size())
    r.row_duals = expand(r.row_duals, reduction.full_row, std::vector<double>(full.num_rows, 0.0));
  else
    r.row_duals.clear();
  return r;
}

}  // namespace

RelaxedPoint Relax(const Instance& instance, const formulation::BigMEncoding& encoding, const RelaxationEngine& engine,
                   const TimeBudget& budget) {
  RelaxedPoint out;
  const Reduction reduction = DropVacuousPairs(encoding);
  out.result = Expand(reduction, encoding.qp, engine(reduction.qp, budget));
  const RelaxationResult& r = out.result;
  std::ostringstream note;
  note << "relaxation " << ToString(r.status) << " (" << r.message << ")";
  out.note = note.str();
  out.usable = static_cast<int>(r.x.size()) == encoding.qp.num_variables && AllFinite(r.x);
  if (r.status == RelaxationStatus::kOptimal && out.usable) {
    out.bound = qp::DualBound(encoding.qp, r.row_duals, r.bound_duals);
    if (!out.bound && std::isfinite(r.objective)) out.bound = r.objective;
  }
  out.u.assign(instance.horizon, std::clamp(instance.ego.v, 0.0, instance.limits.v_max));
  if (out.usable)
    for (int j = 1; j <= instance.horizon; ++j) out.u[j - 1] = r.x[encoding.UIndex(j)];
  return out;
}

std::vector<int> RoundLanes(const PipelineContext& context, double theta) {
  const int horizon = context.instance.horizon;
  std::vector<int> lane(horizon, context.instance.ego.lane);
  if (!context.relaxed.usable) return lane;
  const std::vector<double>& x = context.relaxed.result.x;
  for (int j = 1; j <= horizon; ++j) lane[j - 1] = x[context.encoding.LaneIndex(j)] >= theta ? kOncomingLane : kOwnLane;
  return lane;
}

Sides RoundSides(const Instance& instance, const formulation::ReachableSet& reachable, const std::vector<int>& lane,
                 const std::vector<double>& relaxed_u, bool consistent) {
  const int horizon = instance.horizon;
  const std::vector<double> s = formulation::EgoPositions(instance, relaxed_u);
  const bool have_reach = !reachable.empty && static_cast<int>(reachable.s_min.size()) == horizon + 1;
  Sides sides(instance.vehicles.size(), std::vector<signed char>(horizon, 0));
  for (int p = 0; p < static_cast<int>(instance.vehicles.size()); ++p) {
    const auto& veh = instance.vehicles[p];
    const double f = veh.lane == kOncomingLane ? instance.EgoSpeedFactor() : 0.0;
    for (int j = 1; j <= horizon; ++j) {
      if (lane[j - 1] != veh.lane) continue;
      signed char side = s[j] > veh.s[j] ? 1 : -1;
      if (have_reach) {
        const double c0 = instance.Clearance(p, j);
        // behind needs ŝ - s - c0 - f u >= 0: at best at the slowest profile;
        // ahead needs s - f u >= ŝ + c0: at most s_max - f v_min.
        const bool behind_possible = veh.s[j] - reachable.s_min[j] - c0 - f * reachable.v_min[j] >= 0.0;
        const bool ahead_possible = reachable.s_max[j] - f * reachable.v_min[j] - veh.s[j] - c0 >= 0.0;
        if (side > 0 && !ahead_possible && behind_possible) side = -1;
        if (side < 0 && !behind_possible && ahead_possible) side = 1;
      }
      sides[p][j - 1] = side;
    }
  }
  if (consistent) MakeRunsConsistent(instance, lane, sides);
  return sides;
}

Sides SidesFor(const PipelineContext& context, const std::vector<int>& lane, bool consistent) {
  Sides sides = RoundSides(context.instance, context.reachable, lane, context.relaxed.u, consistent);
  if (context.settings.sides_from_binaries && context.relaxed.usable) {
    const formulation::BigMEncoding& encoding = context.encoding;
    for (int k = 0; k < static_cast<int>(encoding.sides.size()); ++k) {
      const auto [p, j] = encoding.sides[k];
      if (sides[p][j - 1] != 0) sides[p][j - 1] = context.relaxed.result.x[encoding.SideIndex(k)] >= 0.5 ? 1 : -1;
    }
  }
  return sides;
}

}  // namespace overtake::rounding
