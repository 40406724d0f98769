// For one fixed lane sequence D, the exact minimum over u and the ahead/behind sides.
//
// With D fixed, each vehicle p of lane D(j) at step j contributes one disjunction
//   behind:  s(j) + f u(j) <= ŝp(j) - Cp    or    ahead:  s(j) - f u(j) >= ŝp(j) + Cp
// (f = Ml/v̄ for oncoming p, 0 for own-lane p; Cp = Lp + mp(j)). Sides that the reachable set
// rules out are dropped first; a pair with one side left becomes a fixed row. The rest are
// branched on one (step, vehicle) pair at a time, in time order, depth first; the node
// relaxation is the node QP (node_qp.h, path by the setting `qp`) with the rows chosen so far, and a node whose bound
//   QP optimum + constant + γ2 Σ D(j)
// reaches the incumbent is cut off. This is deliberately independent of the gap structure
// the `bnb` backend branches on, so that the two exact backends check each other.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "formulation/reachable_set.h"
#include "solvers/deadline.h"
#include "solvers/node_qp/node_qp.h"
#include "solvers/qp/qp_result.h"
#include "solvers/search_limits.h"
#include "solvers/solution.h"

namespace overtake::solvers::enumeration {

struct Incumbent {
  bool found = false;
  formulation::Plan plan;
  double objective = std::numeric_limits<double>::infinity();
};

struct SideSearchStats {
  // Nodes (the counter of the node limit), root and child QPs, sides that held at the parent's
  // optimum (no QP), the least root bound over the sequences, the deadline time when
  // `incumbent` was first found here.
  solvers::SearchStats search;
  bool stopped = false;    // the deadline or the node limit stopped a sequence's search
  bool uncertain = false;  // some node QP neither solved nor proved infeasible
  double least_open_bound = std::numeric_limits<double>::infinity();  // bounds of cut-off nodes
};

class SideSearch {
 public:
  SideSearch(const formulation::Instance& instance, const formulation::ReachableSet& reachable,
             QpPath qp = QpPath::kAuto);

  // Improves `incumbent` with the best plan of lane sequence `lanes` (H values).
  // `limits`: gaps and node limit (stats->search.nodes_explored counts towards it); the deadline
  // carries the time limit.
  void Solve(const std::vector<int>& lanes, const SearchLimits& limits, const Deadline& deadline,
             Incumbent* incumbent, SideSearchStats* stats);

 private:
  struct Side {
    int j = 0;
    double coeff = 0.0;  // of u(j): +f behind, -f ahead
    double low = 0.0, high = 0.0;
  };
  struct Pair {
    Side behind, ahead;
    bool behind_possible = false, ahead_possible = false;
  };

  void Branch(std::size_t k, const Eigen::VectorXd& x, const qp::WorkingSet& working_set, double objective);
  bool Holds(const Side& side, const Eigen::VectorXd& x) const;
  void SetRow(int r, const Side& side) { model_->SetPositionRow(r, side.j, side.coeff, side.low, side.high); }
  double PruneLevel() const;
  bool LimitReached() const;

  const formulation::Instance& instance_;
  const formulation::ReachableSet& reachable_;
  std::unique_ptr<NodeQp> model_;
  // Per sequence:
  std::vector<Pair> open_;  // pairs still to branch on
  const std::vector<int>* lanes_ = nullptr;
  double lane_cost_ = 0.0;
  const SearchLimits* limits_ = nullptr;
  const Deadline* deadline_ = nullptr;
  Incumbent* incumbent_ = nullptr;
  SideSearchStats* stats_ = nullptr;
  int fixed_rows_ = 0;
};

}  // namespace overtake::solvers::enumeration
