#include "tests/support/random_plan.h"

#include <algorithm>
#include <stdexcept>

#include "formulation/reachable_set.h"
#include "tests/support/rng.h"

namespace overtake::test_support {

formulation::Plan RandomPlan(const formulation::Instance& in, std::uint64_t seed) {
  const formulation::ReachableSet reach = formulation::ComputeReachableSet(in);
  if (reach.empty) throw std::invalid_argument("RandomPlan: (C1)-(C2) are infeasible");
  Rng rng(seed);
  formulation::Plan plan;
  const double pick = rng.Uniform(0.0, 1.0);
  double previous = in.ego.v;
  for (int j = 1; j <= in.horizon; ++j) {
    double u;
    if (pick < 1.0 / 6.0) {
      u = reach.v_max[j];
    } else if (pick < 2.0 / 6.0) {
      u = reach.v_min[j];
    } else {
      const double lo = std::max(0.0, previous + in.limits.a_min * in.dt);
      const double hi = std::min(in.limits.v_max, previous + in.limits.a_max * in.dt);
      u = rng.Uniform(lo, hi);
    }
    plan.u.push_back(u);
    plan.lane.push_back(rng.Chance(0.5) ? 1 : 0);
    previous = u;
  }
  return plan;
}

}  // namespace overtake::test_support
