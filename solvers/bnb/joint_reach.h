// Positions and speeds propagated together through the step options (a presolve of bnb's root).
//
// The position bounds of disjunctive_search.h and the options' ranges of step_options.h look at
// s(j) alone, with the reachable speeds of (C1)-(C2) as a box. That is too weak behind a queue:
// an ego beside the last own-lane vehicle in the oncoming lane must keep s(j) + f u(j) <= high
// (the next oncoming vehicle, widened by its own speed), so the fast way to the gap ahead of the
// queue and the slow way that (C4) allows are different plans, and no position interval knows.
// Here the states x(j) = (s(j), u(j)) of every plan are followed through the options, in the plane:
//
//   X(0) = {(s0, v0)},
//   X(j, k) = conv( ∪_{k'} ( F X(j-1, k') ⊕ W ) ∩ O(j, k) ),   j = 1..H,
//
// with F (s, u) = (s + Ts u, u) and W = {w (Ts/2, 1) : A_min Ts <= w <= A_max Ts} (then
// s(j) = s(j-1) + Ts u(j-1) + Ts w/2 and u(j) = u(j-1) + w are exactly the dynamics and (C2)),
// and O(j, k) the convex set of option k of step j in the plane: 0 <= u <= v̄ (C1),
// s_low <= s <= s_high, and for an oncoming option s - f u >= low and s + f u <= high.
// Validity (no plan of the searched set is cut): by induction on j, every plan of the searched
// set (the options' set, which step_options.h shows holds an optimum) whose s(j) lies in option k
// has x(j) in X(j, k): x(j-1) lies in X(j-1, k') for the option k' it used at step j-1, x(j) is
// F x(j-1) plus a point of W, and x(j) satisfies option k's constraints; the convex hull and the
// union only add points. So an option with an empty X(j, k) holds no such plan and is dropped,
// and s(j) in option k lies between the least and the largest s of X(j, k), which become its
// range. Every half-plane is widened by kSlack so that rounding never cuts a plan.
#pragma once

#include "formulation/instance.h"
#include "solvers/bnb/step_options.h"

namespace overtake::solvers::bnb {

struct JointReachReport {
  int options_dropped = 0;  // options with no reachable state
  int ranges_narrowed = 0;  // options whose position range shrank by more than 1 mm
};

// Drops the unreachable options of every step and narrows the others' ranges to X(j, k).
JointReachReport TightenByJointReach(const formulation::Instance& instance, StepOptions* options);

}  // namespace overtake::solvers::bnb
