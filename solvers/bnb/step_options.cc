#include "solvers/bnb/step_options.h"

#include <algorithm>
#include <limits>

namespace overtake::solvers::bnb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Slack on reachable-set pruning so that rounding never drops a feasible option.
constexpr double kPruneSlack = 1e-7;

struct Interval {
  double low, high;
};

// Gaps [low, high] of the complement of the union of open intervals (closed gaps, possibly points).
std::vector<Interval> Gaps(std::vector<Interval> forbidden) {
  std::sort(forbidden.begin(), forbidden.end(), [](const Interval& a, const Interval& b) {
    return a.low < b.low || (a.low == b.low && a.high < b.high);
  });
  std::vector<Interval> gaps;
  double free_from = -kInf;
  std::size_t i = 0;
  while (i < forbidden.size()) {
    // Merge every interval that overlaps the open union (touching at a point leaves a gap).
    Interval merged = forbidden[i++];
    while (i < forbidden.size() && forbidden[i].low < merged.high) merged.high = std::max(merged.high, forbidden[i++].high);
    gaps.push_back({free_from, merged.low});
    free_from = merged.high;
  }
  gaps.push_back({free_from, kInf});
  return gaps;
}

}  // namespace

StepOptions ComputeStepOptions(const formulation::Instance& instance, const formulation::ReachableSet& reachable) {
  const int horizon = instance.horizon;
  StepOptions out;
  out.ego_speed_factor = instance.EgoSpeedFactor();
  const double f = out.ego_speed_factor;
  out.options.resize(horizon + 1);
  out.advance_min.assign(horizon + 1, 0.0);
  out.advance_max.assign(horizon + 1, 0.0);
  out.minus_low.assign(horizon + 1, -kInf);
  out.plus_high.assign(horizon + 1, kInf);
  for (int j = 1; j <= horizon; ++j) {
    out.advance_min[j] = reachable.s_min[j] - reachable.s_min[j - 1];
    out.advance_max[j] = reachable.s_max[j] - reachable.s_max[j - 1];
  }
  for (int j = 1; j <= horizon; ++j) {
    const double s_min = reachable.s_min[j] - kPruneSlack, s_max = reachable.s_max[j] + kPruneSlack;
    const double width = f * reachable.v_min[j];  // least f u(j)
    std::vector<Interval> own, oncoming;
    for (int p = 0; p < static_cast<int>(instance.vehicles.size()); ++p) {
      const formulation::Vehicle& veh = instance.vehicles[p];
      const double c = instance.Clearance(p, j);
      (veh.lane == formulation::kOwnLane ? own : oncoming).push_back({veh.s[j] - c, veh.s[j] + c});
    }
    auto add = [&](StepOption option, double lo, double hi) {
      option.range_low = std::max(lo, reachable.s_min[j]);
      option.range_high = std::min(hi, reachable.s_max[j]);
      out.options[j].push_back(option);
    };
    const std::vector<Interval> own_gaps = Gaps(own);
    const std::vector<Interval> oncoming_gaps = Gaps(oncoming);
    for (const Interval& gap : own_gaps)
      if (gap.low <= s_max && gap.high >= s_min) add({formulation::kOwnLane, gap.low, gap.high, -kInf, kInf}, gap.low, gap.high);
    // The merged own-lane intervals lie between consecutive gaps.
    for (std::size_t g = 0; g + 1 < own_gaps.size(); ++g) {
      const Interval beside{own_gaps[g].high, own_gaps[g + 1].low};
      for (const Interval& gap : oncoming_gaps) {
        // s in [low + f u, high - f u] ∩ beside with u >= u_min must meet [s_min, s_max].
        const double lo = std::max(gap.low + width, beside.low), hi = std::min(gap.high - width, beside.high);
        if (lo > hi + kPruneSlack || lo > s_max || hi < s_min) continue;
        add({formulation::kOncomingLane, beside.low, beside.high, gap.low, gap.high}, lo, hi);
      }
    }
  }
  return out;
}

}  // namespace overtake::solvers::bnb
