// Depth-first branch-and-bound over the step options of docs/formulation.md's problem.
//
// A node at depth k has chosen one option (lane and gap, see step_options.h) for each of
// the steps 1..k. Steps after k carry position bounds L(j) <= s(j) <= U(j) propagated from
// the node's own step: every plan below the node has s(j) in some option of step j and
// advances s(j) - s(j-1) within [advance_min(j), advance_max(j)], so
//   U(j) = max{ x in ∪ options(j) : x <= U(j-1) + advance_max(j) },
//   L(j) = min{ x in ∪ options(j) : x >= L(j-1) + advance_min(j) }.
// (An ego behind a vehicle it cannot pass stays behind it: no convex hull sees that.) A step
// whose reachable options are all in the oncoming lane is forced, and costs γ2 in every plan.
// Each node also carries the states (s(j), u(j)) its own path can reach (joint_reach.h): empty
// proves it empty, and their positions bound s(j). The node's relaxation is the node QP
// (node_qp.h: dense condensed or sparse states, by the setting `qp`) with its option rows, these
// bounds and the bounds on s(j) ∓ f u(j) of joint_reach.h (the chosen option's at the decided
// steps, the step's at the others), and
//   bound(node) = QP optimum + constant + γ2 (Σ_{j<=k} D(j) + #{j > k : forced at the node})
// is a lower bound on every plan below it.
// At an undecided step the rows on s(j) ∓ f u(j) are the loosest of the step's options within
// [L(j), U(j)] (each at least what its range and 0 <= u <= v̄ imply).
// Before branching, a node whose relaxation puts some later step in a hole between its options,
// or in the oncoming lane for free beside a vehicle it could also stay behind or ahead of, is
// split there into the plans below, above and (for the lane) in the oncoming lane in between
// (Split, in the .cc); the relaxation's own plan, where it is one, is tried as an incumbent at
// every node. Otherwise branching is on the earliest undecided step (its options are few, and
// earlier steps constrain later positions through s(j)), children in increasing bound order. A
// child whose option already holds at the parent's optimum inherits it without a QP solve, so
// the first dive follows the relaxation to a feasible leaf at almost no cost.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "solvers/bnb/joint_reach.h"
#include "solvers/bnb/step_options.h"
#include "solvers/deadline.h"
#include "solvers/node_qp/node_qp.h"
#include "solvers/qp/qp_result.h"
#include "solvers/search_limits.h"
#include "solvers/solution.h"

namespace overtake::solvers::bnb {

struct SearchResult {
  bool complete = false;        // the whole tree was explored (no limit stopped it)
  bool certified = true;        // every QP at a node was solved or proven infeasible
  bool has_plan = false;
  formulation::Plan plan;
  double objective = std::numeric_limits<double>::infinity();
  double bound = -std::numeric_limits<double>::infinity();  // proven lower bound on the optimum
  // Nodes (the counter of the node limit), QPs (root, children, Lagrangian bounds), inherited
  // children, the root's bound, the deadline time of the first plan (0: the given incumbent).
  solvers::SearchStats stats;
  std::string message;
};

class DisjunctiveSearch {
 public:
  // `limits`: gaps and node limit (the deadline given to Run carries the time limit); `qp`: the
  // node QP path.
  DisjunctiveSearch(const formulation::Instance& instance, const StepOptions& options, const SearchLimits& limits,
                    QpPath qp = QpPath::kAuto);

  // Runs the search; `incumbent` (a feasible plan with its objective) seeds the pruning.
  SearchResult Run(const Deadline& deadline, const formulation::Plan* incumbent, double incumbent_objective);

 private:
  // Position bounds L(j) <= s(j) <= U(j), j = 0..H, and the number of forced steps after depth.
  struct Bounds {
    std::vector<double> low, high;
    int forced_after = 0;
    // s(j) - f u(j) >= minus_low and s(j) + f u(j) <= plus_high at the node's own step j (from
    // its states, joint_reach.h).
    double minus_low = -std::numeric_limits<double>::infinity();
    double plus_high = std::numeric_limits<double>::infinity();
    // Per step: 1 when a lane split left the step to its oncoming options only.
    std::vector<char> oncoming;
    // Per undecided step: its bounds on s(j) - f u(j) and s(j) + f u(j) (UndecidedSpeedBounds).
    std::vector<double> speed_low, speed_high;
  };
  // Where Split cuts a node: at `step`, into s(step) <= below and s(step) >= above (and, for a lane
  // split, the oncoming lane in between). `lane`: the relaxed s(step) lies in oncoming options
  // only; else in no option at all (a hole).
  struct SplitPoint {
    int step = 0;
    bool lane = false;
    double below = 0.0, above = 0.0;
  };
  struct Node {
    double bound = 0.0;
    double qp_objective = 0.0;
    int lanes_used = 0;
    Eigen::VectorXd x;
    qp::WorkingSet working_set;
    Bounds bounds;
    ReachPolygon reach;  // states (s, u) of the node's path at its own step (joint_reach.h)
  };
  struct Child {
    int option = 0;
    Node node;
  };

  void Dive(int depth, const Node& node);
  // The node's relaxation as a plan (its x, and per undecided step the own lane where s(j) lies in
  // an own-lane gap, else the oncoming lane where (C4) holds): the incumbent when it is better.
  void TryRelaxationPlan(int depth, const Node& node);
  // Splits `node` (depth decided steps) at the point of FindSplit and dives into the parts
  // (the comment above Split in the .cc); false when there is none.
  bool Split(int depth, const Node& node);
  // Among the undecided steps i > depth + 1, the one whose relaxed s(i) lies deepest (farthest
  // from both ends) in a hole between the step's options within the node's bounds, or in a
  // stretch where only oncoming options are left although the step has own-lane ones: `below` is
  // the largest option end under s(i) (own-lane option end for a lane split), `above` the least
  // start over it. False when every such s(i) lies in an own-lane option or the step is forced.
  bool FindSplit(int depth, const Node& node, SplitPoint* split) const;
  // Evaluates a node *c below `parent` (bounds and lanes_used set, counted as a node): the
  // child of `option` at step j, or (option == nullptr) a part of a split of `parent` at depth j.
  // Its QP (or the parent's optimum where that meets its rows), its bound and the lane-term
  // bound; false when it is cut off (recorded in pruned_min_), infeasible or its QP stopped.
  bool Evaluate(int j, const StepOption* option, const Node& parent, Node* c);
  // The rows of such a node, and the parent's again.
  void SetChildRows(int j, const StepOption* option, const Bounds& bounds);
  void SetParentRows(int j, const StepOption* option, const Bounds& bounds);
  // Whether x meets the rows of every step after depth under `bounds` (positions, s ∓ f u).
  bool WithinBounds(int depth, const Bounds& bounds, const Eigen::VectorXd& x) const;
  // Propagates the bounds of step `from` (an undecided step after `depth`) forward to H and
  // backward to depth + 1, and recounts the forced steps; false when some step is left without
  // an option.
  bool Repropagate(int depth, int from, Bounds* bounds);
  // Narrows bounds to `option` at step j and propagates them to steps j+1..H, from the states
  // `from` of the parent's path at step j - 1 (sets `reach` to the child's at step j; j = 0: the
  // start, `from` unused); false when some step is left without a reachable option.
  bool Narrow(int j, const StepOption& option, const ReachPolygon& from, Bounds* bounds, ReachPolygon* reach);
  // The one-step advance bounds swept forward over the steps from..H, and backward over H-1..to;
  // false when some step is left without an option.
  bool SweepForward(int from, Bounds* bounds) const;
  bool SweepBackward(int to, Bounds* bounds) const;
  // Narrows L(i), U(i) to the hull of step i's options within [lo, hi] (Snap); false when none is.
  bool Tighten(int i, double lo, double hi, Bounds* bounds) const;
  // The forced steps after depth and the bounds on s ∓ f u of the undecided steps, from `bounds`.
  void Recount(int depth, Bounds* bounds) const;
  // The hull [low, high] of step i's options within [lo, hi] (each option's range clipped to
  // it), and whether an own-lane option is among them; false when none is.
  bool Snap(int i, bool oncoming_only, double lo, double hi, double* low, double* high, bool* own_lane) const;
  // Rows of a node at depth j: its option rows at step j (when option != nullptr), and
  // the position bounds of steps j..H.
  void SetRows(int j, const StepOption* option, const Bounds& bounds);
  // Rows R1, R2 of step i: s(i) - f u(i) >= minus_low and s(i) + f u(i) <= plus_high, each
  // cleared when infinite.
  void SetSpeedRows(int i, double minus_low, double plus_high);
  // The bounds on s(i) ∓ f u(i) of an undecided step i under `bounds`.
  void UndecidedSpeedBounds(int i, const Bounds& bounds, double* minus_low, double* plus_high) const;
  // Rows R1, R2 of an undecided step i: the step's bounds on s(i) ∓ f u(i).
  void SetUndecidedRows(int i);
  bool Satisfies(int j, const StepOption& option, const Bounds& bounds, const Eigen::VectorXd& x) const;
  // The model's QP from `warm_start` (none: cold), counted in the stats.
  const NodeQpResult& SolveQp(const qp::WorkingSet* warm_start);
  double Bound(double qp_objective, int lanes_used, int forced_after) const;
  // A second lower bound for a child at depth j that is not yet cut off (see its comment in the .cc):
  // the QP with the Lagrangian lane terms of its undecided steps; -inf when it cannot cut.
  // `option`: the child's option at step j; nullptr for a half of a split at depth j.
  double LaneTermBound(int j, const StepOption* option, const Node& child, const Node& parent);
  double PruneLevel() const;
  bool LimitReached();

  const formulation::Instance& instance_;
  const StepOptions& options_;
  SearchLimits limits_;
  std::unique_ptr<NodeQp> model_;
  JointReach joint_;
  std::vector<std::vector<Child>> children_;  // per depth, reused
  std::vector<std::vector<int>> order_;       // per depth: children in visiting order
  std::vector<double> lane_weight_, lane_top_;  // per step: λ_j and a_j of LaneTermBound
  std::vector<int> path_;                     // chosen option per step (index j)
  std::vector<int> lanes_;                    // workspace of TryRelaxationPlan
  std::vector<char> speed_row_live_;          // per extra row: its coefficients are set (SetSpeedRows)
  const Deadline* deadline_ = nullptr;
  SearchResult result_;
  double pruned_min_ = std::numeric_limits<double>::infinity();  // least bound cut off
  bool stopped_ = false;
};

}  // namespace overtake::solvers::bnb
