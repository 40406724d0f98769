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
//
// Besides the ranges, every option gets the extremes of s(j) - f u(j) and s(j) + f u(j) over
// X(j, k) (linear functions: their extremes over a polygon are at its vertices), and each step the
// least and largest of them over its options: the node QP holds them as rows (disjunctive_search.h),
// so that a plan in the own lane at step j is also held to s(j) + f u(j) <= plus_high, which no
// position bound says. Every node of the search advances its own path's states by one step
// (Advance: conv(F X ⊕ W) ∩ O, the chosen option instead of the union): an empty set proves the
// node empty. Running the whole recursion from every node as well halved the nodes of dense/hard
// before these rows and saved none after them, at twice the cost of a node (docs/decisions/core.md).
#pragma once

#include <vector>

#include "formulation/instance.h"
#include "solvers/bnb/step_options.h"

namespace overtake::solvers::bnb {

struct ReachPoint {
  double s, u;
};
// A convex polygon in (s, u), counter-clockwise; 1 or 2 points when degenerate, empty when no state.
using ReachPolygon = std::vector<ReachPoint>;

class JointReach {
 public:
  JointReach(const formulation::Instance& instance, const StepOptions& options);

  // X(0) = {(s0, v0)}.
  ReachPolygon Start() const;
  // conv(F X ⊕ W) ∩ O ∩ {lo <= s <= hi}: the states at step j through `option` (O) of the states X at step j - 1.
  void Advance(const ReachPolygon& from, const StepOption& option, double lo, double hi, ReachPolygon* out);
  // From the states `from` at step j, X(i, k) for every option k of the steps i = j+1..H, each
  // clipped to low[i] <= s <= high[i]; narrows low[i], high[i] to the positions reached and sets
  // own_lane[i] when an own-lane option is reached. False when some step reaches no option.
  // With `extents`, also the extremes of s and s ± f u over every X(i, k) (low > high: empty,
  // or the option was not reached) in (*extents)[i][k] for the steps reached.
  struct Extent {
    double low, high;           // least and largest s(i)
    double minus_low, plus_high;  // least s(i) - f u(i), largest s(i) + f u(i)
  };
  bool Propagate(int j, const ReachPolygon& from, std::vector<double>* low, std::vector<double>* high,
                 std::vector<char>* own_lane, std::vector<std::vector<Extent>>* extents = nullptr);

 private:
  const formulation::Instance& instance_;
  const StepOptions& options_;
  std::vector<ReachPolygon> previous_, current_, advanced_;  // workspace of Propagate
  std::vector<ReachPoint> points_;
  ReachPolygon clipped_, scratch_;
};

// The extremes of s, s - f u and s + f u over `states` (linear functions: attained at its
// vertices); low > high when `states` is empty.
JointReach::Extent ExtentOf(const ReachPolygon& states, double f);

struct JointReachReport {
  int options_dropped = 0;  // options with no reachable state
  int ranges_narrowed = 0;  // options whose position range shrank by more than 1 mm
};

// Drops the unreachable options of every step, narrows the others' ranges to X(j, k) and sets
// their bounds on s(j) ± f u(j) (StepOption::minus_low, plus_high) and the step's.
JointReachReport TightenByJointReach(const formulation::Instance& instance, StepOptions* options);

}  // namespace overtake::solvers::bnb
