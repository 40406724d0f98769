// Random plans for property tests: speeds inside (C1)-(C2), lanes at random.
#pragma once

#include <cstdint>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace overtake::test_support {

// A random walk inside (C1)-(C2): u(j) uniform in
//   [max(0, u(j-1) + A_min Ts), min(v̄, u(j-1) + A_max Ts)],
// or, each with probability 1/6, the reachable set's fastest or slowest profile (where the
// big-M constants are tight). D(j) is 0 or 1 with equal chance. Requires a non-empty
// reachable set (v0 + A_min Ts <= v̄).
formulation::Plan RandomPlan(const formulation::Instance& instance, std::uint64_t seed);

}  // namespace overtake::test_support
