// Contingency passes (control.pass_rule = contingency; docs/decisions/sim.md): a nominal plan's
// first step is taken only when, from where it leads, a plan back in the own lane by the end of
// the horizon exists against the worst case. The check is one ordinary overtake-miqp/1 solve: the
// worst-case problem advanced by that first step (AfterFirstStep), whose optimum, put behind the
// first step, is a full plan that the independent checker must find feasible for the worst case.
#pragma once

#include <optional>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "solvers/solution.h"

namespace overtake::control {

// `worst` one step on: the ego at s(1) = s0 + Ts (v0 + u1) / 2 with v = u1 in lane d1; every
// vehicle's prediction advanced one step, ŝ'(j) = ŝ(j + 1) and v̂'(j) = v̂(j + 1) for j < H, the
// last extrapolated linearly (ŝ'(H) = 2 ŝ(H) - ŝ(H - 1), v̂'(H) = v̂(H)); back in the own lane
// at steps H - 1 and H (step H of `worst` and the extrapolated one).
formulation::Instance AfterFirstStep(const formulation::Instance& worst, double u1, int d1);

// The exit plan of `nominal`: its first step (u1, d1), then u(1..H-1), D(1..H-1) of `exit`, the
// solve of AfterFirstStep(worst, u1, d1); returned only when the independent checker finds it
// feasible for `worst` on (C1)-(C4), else nullopt (also when `exit` has no plan).
std::optional<formulation::Plan> ExitPlan(const formulation::Instance& worst, const formulation::Plan& nominal,
                                          const solvers::Solution& exit);

}  // namespace overtake::control
