// Reachable-set bounds of the ego under (C1)-(C2) alone.
#pragma once

#include <vector>

#include "formulation/instance.h"

namespace overtake::formulation {

// Bounds on u(j) and s(j), j = 0..H (index j), over every u satisfying (C1)-(C2):
//   v_max(j) = min(v̄, v0 + j A_max Ts),   v_min(j) = max(0, v0 + j A_min Ts)   (j >= 1),
// and s_max / s_min are the trapezoid positions of those two profiles. Both profiles
// satisfy (C1)-(C2) themselves (when the set is non-empty) and are the pointwise
// maximum / minimum of all that do, so every bound here is attained: they are tight.
struct ReachableSet {
  bool empty = false;  // true when no u satisfies (C1)-(C2): v0 + A_min Ts > v̄
  std::vector<double> v_min, v_max, s_min, s_max;
};

ReachableSet ComputeReachableSet(const Instance& instance);

}  // namespace overtake::formulation
