#include "tests/support/infeasibility.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "formulation/reachable_set.h"

namespace overtake::test_support {
namespace {

using formulation::Instance;

// True when the union of the open intervals (a, b) covers the closed [lo, hi]: sweep a point
// `cur` that must still be covered; every interval starting before it may push it to its end.
bool Covers(std::vector<std::pair<double, double>> intervals, double lo, double hi) {
  std::sort(intervals.begin(), intervals.end());
  double cur = lo;
  std::size_t next = 0;
  while (true) {
    double reach = cur;
    for (; next < intervals.size() && intervals[next].first < cur; ++next)
      reach = std::max(reach, intervals[next].second);
    if (reach <= cur) return false;  // cur itself lies in no interval
    cur = reach;
    if (cur > hi) return true;
  }
}

// The forbidden intervals of the vehicles in `lane` at step j, shrunk by `slack`.
std::vector<std::pair<double, double>> Forbidden(const Instance& in, int lane, int j,
                                                 double min_speed, double slack) {
  std::vector<std::pair<double, double>> out;
  for (int p = 0; p < static_cast<int>(in.vehicles.size()); ++p) {
    if (in.vehicles[p].lane != lane) continue;
    double half = in.Clearance(p, j) - slack;
    if (lane == formulation::kOncomingLane) half += in.EgoSpeedFactor() * min_speed;
    if (half > 0) out.push_back({in.vehicles[p].s[j] - half, in.vehicles[p].s[j] + half});
  }
  return out;
}

}  // namespace

int InfeasibilityWitness(const Instance& in, double slack) {
  const formulation::ReachableSet reach = formulation::ComputeReachableSet(in);
  if (reach.empty) return 0;
  for (int j = 1; j <= in.horizon; ++j) {
    const double lo = reach.s_min[j], hi = reach.s_max[j];
    if (Covers(Forbidden(in, formulation::kOwnLane, j, reach.v_min[j], slack), lo, hi) &&
        Covers(Forbidden(in, formulation::kOncomingLane, j, reach.v_min[j], slack), lo, hi))
      return j;
  }
  return -1;
}

}  // namespace overtake::test_support
