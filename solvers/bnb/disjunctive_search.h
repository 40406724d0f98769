// Depth-first branch-and-bound over the step options of docs/formulation.md's problem.
//
// A node at depth k has chosen one option (lane and gap, see step_options.h) for each of
// the steps 1..k; steps after k only carry their convex hull row hull_low <= s(j) <= hull_high.
// Its relaxation is the condensed QP with those rows, and
//   bound(node) = QP optimum + constant + γ2 (Σ_{j<=k} D(j) + #{j > k : lane forced})
// is a lower bound on every plan below it: dropping the disjunctions of steps > k only
// enlarges the set, and each forced step costs γ2 in every plan.
// Branching is on the earliest undecided step (its options are few, and earlier steps
// constrain later positions through s(j)), children in increasing bound order. A child whose
// option already holds at the parent's optimum inherits it without a QP solve, so the first
// dive follows the relaxation to a feasible leaf at almost no cost.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "solvers/bnb/step_options.h"
#include "solvers/condensed/condensed_qp.h"
#include "solvers/deadline.h"
#include "solvers/qp/active_set_solver.h"

namespace overtake::solvers::bnb {

struct SearchLimits {
  double absolute_gap = 1e-6;         // prune a node when bound >= incumbent - max(absolute_gap,
  double relative_gap = 1e-6;         //   relative_gap |incumbent|)
  std::int64_t node_limit = 1000000;  // stop after this many evaluated nodes
};

struct SearchResult {
  bool complete = false;        // the whole tree was explored (no limit stopped it)
  bool certified = true;        // every QP at a node was solved or proven infeasible
  bool has_plan = false;
  formulation::Plan plan;
  double objective = std::numeric_limits<double>::infinity();
  double bound = -std::numeric_limits<double>::infinity();  // proven lower bound on the optimum
  std::int64_t nodes = 0;
  std::string message;
};

class DisjunctiveSearch {
 public:
  DisjunctiveSearch(const formulation::Instance& instance, const StepOptions& options, SearchLimits limits);

  // Runs the search; `incumbent` (a feasible plan with its objective) seeds the pruning.
  SearchResult Run(const Deadline& deadline, const formulation::Plan* incumbent, double incumbent_objective);

 private:
  struct Child {
    int option = 0;
    double bound = 0.0;
    double qp_objective = 0.0;
    Eigen::VectorXd x;
    qp::WorkingSet working_set;
  };

  void Dive(int depth, const Eigen::VectorXd& x, const qp::WorkingSet& working_set, double qp_objective,
            int lanes_used);
  void ApplyOption(int j, const StepOption& option);
  void RestoreStep(int j);
  bool Satisfies(int j, const StepOption& option, const Eigen::VectorXd& x) const;
  double Bound(double qp_objective, int lanes_used, int depth) const;
  double PruneLevel() const;
  bool LimitReached();

  const formulation::Instance& instance_;
  const StepOptions& options_;
  SearchLimits limits_;
  CondensedQp model_;
  qp::ActiveSetSolver solver_;
  std::vector<int> forced_after_;             // #{j' > j : lane forced}, index j
  std::vector<std::vector<Child>> children_;  // per depth, reused
  std::vector<std::vector<int>> order_;       // per depth: children in visiting order
  std::vector<int> path_;                     // chosen option per step (index j)
  const Deadline* deadline_ = nullptr;
  SearchResult result_;
  double pruned_min_ = std::numeric_limits<double>::infinity();  // least bound cut off
  bool stopped_ = false;
};

}  // namespace overtake::solvers::bnb
