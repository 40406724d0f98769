#include "solvers/enumeration/side_search.h"

#include <algorithm>
#include <cmath>

namespace overtake::solvers::enumeration {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPruneSlack = 1e-7;      // reachable-set pruning never drops a feasible side
constexpr double kInheritTolerance = 1e-9;
}  // namespace

SideSearch::SideSearch(const formulation::Instance& instance, const formulation::ReachableSet& reachable, QpPath qp)
    : instance_(instance),
      reachable_(reachable),
      model_(MakeNodeQp(qp, instance, instance.horizon * static_cast<int>(instance.vehicles.size()))) {}

bool SideSearch::Holds(const Side& side, const Eigen::VectorXd& x) const {
  const double value = model_->Position(side.j, x) + side.coeff * x(side.j - 1);
  return value >= side.low - kInheritTolerance && value <= side.high + kInheritTolerance;
}

double SideSearch::PruneLevel() const {
  return incumbent_->found ? limits_->PruneLevel(incumbent_->objective) : kInf;
}

bool SideSearch::LimitReached() const {
  return deadline_->Expired() || stats_->search.nodes_explored >= limits_->node_limit;
}

void SideSearch::Solve(const std::vector<int>& lanes, const SearchLimits& limits, const Deadline& deadline,
                       Incumbent* incumbent, SideSearchStats* stats) {
  lanes_ = &lanes;
  limits_ = &limits;
  deadline_ = &deadline;
  incumbent_ = incumbent;
  stats_ = stats;
  lane_cost_ = 0.0;
  for (int d : lanes) lane_cost_ += instance_.weights.lane * d;

  const int horizon = instance_.horizon;
  const int rows = horizon * static_cast<int>(instance_.vehicles.size());
  for (int r = 0; r < rows; ++r) model_->ClearRow(r);
  open_.clear();
  fixed_rows_ = 0;
  const double f = instance_.EgoSpeedFactor();
  for (int j = 1; j <= horizon; ++j) {
    for (int p = 0; p < static_cast<int>(instance_.vehicles.size()); ++p) {
      const formulation::Vehicle& veh = instance_.vehicles[p];
      if (veh.lane != lanes[j - 1]) continue;
      const double fp = veh.lane == formulation::kOncomingLane ? f : 0.0;
      const double c = instance_.Clearance(p, j);
      Pair pair;
      pair.behind = {j, fp, -kInf, veh.s[j] - c};
      pair.ahead = {j, -fp, veh.s[j] + c, kInf};
      // s(j) ± f u(j) over the reachable set: s and u are both least / greatest on one profile.
      pair.behind_possible = reachable_.s_min[j] + fp * reachable_.v_min[j] <= veh.s[j] - c + kPruneSlack;
      pair.ahead_possible = reachable_.s_max[j] - fp * reachable_.v_min[j] >= veh.s[j] + c - kPruneSlack;
      if (!pair.behind_possible && !pair.ahead_possible) return;  // this sequence holds no plan
      if (pair.behind_possible != pair.ahead_possible) SetRow(fixed_rows_++, pair.behind_possible ? pair.behind : pair.ahead);
      else open_.push_back(pair);
    }
  }
  ++stats_->search.nodes_explored;
  const NodeQpResult& root = model_->Solve(nullptr);
  ++stats_->search.qps_solved;
  stats_->search.qp_iterations += root.iterations;
  if (root.status == qp::QpStatus::kInfeasible) return;
  if (root.status != qp::QpStatus::kOptimal) {
    stats_->uncertain = true;
    return;
  }
  const double objective = root.objective;
  const double root_bound = objective + model_->constant() + lane_cost_;
  if (!stats_->search.root_bound || root_bound < *stats_->search.root_bound) stats_->search.root_bound = root_bound;
  if (objective + model_->constant() + lane_cost_ >= PruneLevel()) {
    stats_->least_open_bound = std::min(stats_->least_open_bound, objective + model_->constant() + lane_cost_);
    return;
  }
  const Eigen::VectorXd x = root.x;
  const qp::WorkingSet working_set = root.working_set;
  Branch(0, x, working_set, objective);
}

void SideSearch::Branch(std::size_t k, const Eigen::VectorXd& x, const qp::WorkingSet& working_set, double objective) {
  const double bound = objective + model_->constant() + lane_cost_;
  if (bound >= PruneLevel()) {
    stats_->least_open_bound = std::min(stats_->least_open_bound, bound);
    return;
  }
  if (LimitReached()) {
    stats_->stopped = true;
    stats_->least_open_bound = std::min(stats_->least_open_bound, bound);
    return;
  }
  if (k == open_.size()) {
    if (!incumbent_->found) stats_->search.first_incumbent_ms = deadline_->ElapsedMs();
    incumbent_->found = true;
    incumbent_->objective = bound;
    incumbent_->plan.u.assign(x.data(), x.data() + instance_.horizon);
    incumbent_->plan.lane = *lanes_;
    return;
  }
  const Pair& pair = open_[k];
  const int row = fixed_rows_ + static_cast<int>(k);
  // The side that holds at x first (it inherits x), then the other.
  const bool behind_first = Holds(pair.behind, x) || !Holds(pair.ahead, x);
  for (int pass = 0; pass < 2; ++pass) {
    const bool behind = (pass == 0) == behind_first;
    if (behind ? !pair.behind_possible : !pair.ahead_possible) continue;
    const Side& side = behind ? pair.behind : pair.ahead;
    SetRow(row, side);
    ++stats_->search.nodes_explored;
    if (Holds(side, x)) {
      ++stats_->search.nodes_inherited;
      Branch(k + 1, x, working_set, objective);
    } else {
      const NodeQpResult& r = model_->Solve(&working_set);
      ++stats_->search.qps_solved;
      stats_->search.qp_iterations += r.iterations;
      if (r.status == qp::QpStatus::kOptimal) {
        const Eigen::VectorXd child_x = r.x;
        const qp::WorkingSet child_ws = r.working_set;
        Branch(k + 1, child_x, child_ws, r.objective);
      } else if (r.status != qp::QpStatus::kInfeasible) {
        stats_->uncertain = true;
      }
    }
    model_->ClearRow(row);
  }
}

}  // namespace overtake::solvers::enumeration
