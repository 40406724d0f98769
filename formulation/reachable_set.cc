#include "formulation/reachable_set.h"

#include <algorithm>

#include "formulation/plan.h"

namespace overtake::formulation {

ReachableSet ComputeReachableSet(const Instance& instance) {
  const int horizon = instance.horizon;
  const Limits& lim = instance.limits;
  const double v0 = instance.ego.v;
  ReachableSet set;
  // u(1) >= v0 + A_min Ts must meet u(1) <= v̄; after that the slowest profile only falls.
  set.empty = v0 + lim.a_min * instance.dt > lim.v_max;
  std::vector<double> fast(horizon), slow(horizon);
  for (int j = 1; j <= horizon; ++j) {
    fast[j - 1] = std::min(lim.v_max, v0 + j * lim.a_max * instance.dt);
    slow[j - 1] = std::clamp(v0 + j * lim.a_min * instance.dt, 0.0, lim.v_max);
  }
  set.v_max.assign(1, v0);
  set.v_max.insert(set.v_max.end(), fast.begin(), fast.end());
  set.v_min.assign(1, v0);
  set.v_min.insert(set.v_min.end(), slow.begin(), slow.end());
  set.s_max = EgoPositions(instance, fast);
  set.s_min = EgoPositions(instance, slow);
  return set;
}

}  // namespace overtake::formulation
