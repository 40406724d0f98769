// A sufficient certificate of infeasibility that needs no solver.
#pragma once

#include "formulation/instance.h"

namespace overtake::test_support {

// Returns a step j (1..H) at which every position s(j) the ego can reach under (C1)-(C2)
// is forbidden in both lanes: inside some own-lane vehicle's interval
// (ŝp(j) - Lp - mp(j), ŝp(j) + Lp + mp(j)) and inside some oncoming vehicle's interval of
// half-width Lq + mq(j) + (Ml/v̄) v_min(j) (the smallest the u(j) term can make it). Returns 0
// when (C1)-(C2) alone are infeasible (v0 + A_min Ts > v̄), and -1 when no certificate is
// found (the instance may still be infeasible). `slack` (m) shrinks every interval, so a
// certificate survives the feasibility tolerance.
int InfeasibilityWitness(const formulation::Instance& instance, double slack = 1e-3);

}  // namespace overtake::test_support
