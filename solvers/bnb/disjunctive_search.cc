#include "solvers/bnb/disjunctive_search.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <cstdio>
#include <cstdlib>

namespace overtake::solvers::bnb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A parent optimum that meets a child's rows within this (m) is the child's optimum too.
constexpr double kInheritTolerance = 1e-9;
// Rows per step after the H rate rows: R0 = s(j) in the hull, or in the option's own-lane gap or
// interval; R1 = s(j) - f u(j) >= low and R2 = s(j) + f u(j) <= high for an oncoming gap.
constexpr int kRowsPerStep = 3;

}  // namespace

DisjunctiveSearch::DisjunctiveSearch(const formulation::Instance& instance, const StepOptions& options,
                                     SearchLimits limits)
    : instance_(instance),
      options_(options),
      limits_(limits),
      model_(instance, kRowsPerStep * instance.horizon) {
  const int horizon = instance.horizon;
  forced_after_.assign(horizon + 1, 0);
  for (int j = horizon - 1; j >= 0; --j) forced_after_[j] = forced_after_[j + 1] + (options_.lane_forced[j + 1] ? 1 : 0);
  children_.resize(horizon + 1);
  order_.resize(horizon + 1);
  for (int j = 1; j <= horizon; ++j) {
    children_[j].resize(options_.options[j].size());
    order_[j].reserve(options_.options[j].size());
  }
  path_.assign(horizon + 1, -1);
  for (int j = 1; j <= horizon; ++j) RestoreStep(j);
}

void DisjunctiveSearch::RestoreStep(int j) {
  const int r = model_.FirstExtraRow() + kRowsPerStep * (j - 1);
  model_.SetPositionRow(r, j, 0.0, options_.hull_low[j], options_.hull_high[j]);
  model_.ClearRow(r + 1);
  model_.ClearRow(r + 2);
}

void DisjunctiveSearch::ApplyOption(int j, const StepOption& option) {
  const int r = model_.FirstExtraRow() + kRowsPerStep * (j - 1);
  model_.SetPositionRow(r, j, 0.0, option.s_low, option.s_high);
  if (option.lane == formulation::kOwnLane) return;
  const double f = options_.ego_speed_factor;
  model_.SetPositionRow(r + 1, j, -f, option.low, kInf);
  model_.SetPositionRow(r + 2, j, f, -kInf, option.high);
}

bool DisjunctiveSearch::Satisfies(int j, const StepOption& option, const Eigen::VectorXd& x) const {
  const double s = model_.Position(j, x);
  if (s < option.s_low - kInheritTolerance || s > option.s_high + kInheritTolerance) return false;
  if (option.lane == formulation::kOwnLane) return true;
  const double fu = options_.ego_speed_factor * x(j - 1);
  return s - fu >= option.low - kInheritTolerance && s + fu <= option.high + kInheritTolerance;
}

double DisjunctiveSearch::Bound(double qp_objective, int lanes_used, int depth) const {
  return qp_objective + model_.constant() + instance_.weights.lane * (lanes_used + forced_after_[depth]);
}

double DisjunctiveSearch::PruneLevel() const {
  if (!result_.has_plan) return kInf;
  const double gap = std::max(limits_.absolute_gap, limits_.relative_gap * std::abs(result_.objective));
  return result_.objective - gap;
}

bool DisjunctiveSearch::LimitReached() {
  if (!stopped_ && (result_.nodes >= limits_.node_limit || deadline_->Expired())) stopped_ = true;
  return stopped_;
}

SearchResult DisjunctiveSearch::Run(const Deadline& deadline, const formulation::Plan* incumbent,
                                    double incumbent_objective) {
  deadline_ = &deadline;
  result_ = SearchResult{};
  pruned_min_ = kInf;
  stopped_ = false;
  if (incumbent != nullptr) {
    result_.has_plan = true;
    result_.plan = *incumbent;
    result_.objective = incumbent_objective;
  }
  for (int j = 1; j <= instance_.horizon; ++j)
    if (options_.options[j].empty()) {
      result_.complete = true;
      result_.bound = kInf;
      result_.message = "step " + std::to_string(j) + " has no reachable position outside every safety interval";
      return result_;
    }
  const qp::QpResult& root = solver_.Solve(model_.problem());
  ++result_.nodes;
  if (root.status == qp::QpStatus::kInfeasible) {
    result_.complete = true;
    result_.bound = kInf;
    result_.message = "the root relaxation is infeasible";
    return result_;
  }
  if (root.status != qp::QpStatus::kOptimal) {
    result_.certified = false;
    result_.message = "root QP: " + root.message;
    return result_;
  }
  const Eigen::VectorXd x = root.x;
  const qp::WorkingSet working_set = root.working_set;
  const double root_objective = root.objective;
  Dive(0, x, working_set, root_objective, 0);

  result_.complete = !stopped_;
  // Every node was explored or cut off at a bound >= pruned_min_ (or, when stopped, still open).
  result_.bound = std::min(pruned_min_, result_.has_plan ? result_.objective : kInf);
  return result_;
}

void DisjunctiveSearch::Dive(int depth, const Eigen::VectorXd& x, const qp::WorkingSet& working_set,
                             double qp_objective, int lanes_used) {
  const int horizon = instance_.horizon;
  if (depth == horizon) {
    const double objective = Bound(qp_objective, lanes_used, depth);
    if (!result_.has_plan || objective < result_.objective) {
      result_.has_plan = true;
      result_.objective = objective;
      if (std::getenv("BNB_TRACE")) fprintf(stderr, "incumbent %.6f at node %ld\n", objective, (long)result_.nodes);
      result_.plan.u.assign(x.data(), x.data() + horizon);
      result_.plan.lane.resize(horizon);
      for (int j = 1; j <= horizon; ++j) result_.plan.lane[j - 1] = options_.options[j][path_[j]].lane;
    }
    return;
  }
  const int j = depth + 1;
  const std::vector<StepOption>& options = options_.options[j];
  std::vector<Child>& children = children_[j];
  int count = 0;
  for (int o = 0; o < static_cast<int>(options.size()); ++o) {
    if (LimitReached()) {
      // Children not evaluated stay open; the parent's bound covers them.
      pruned_min_ = std::min(pruned_min_, Bound(qp_objective, lanes_used, depth));
      break;
    }
    const StepOption& option = options[o];
    Child& child = children[count];
    child.option = o;
    ++result_.nodes;
    if (Satisfies(j, option, x)) {
      child.x = x;
      child.working_set = working_set;
      child.qp_objective = qp_objective;
    } else {
      ApplyOption(j, option);
      const qp::QpResult& r = solver_.Solve(model_.problem(), &working_set);
      RestoreStep(j);
      if (r.status == qp::QpStatus::kInfeasible) continue;
      if (r.status != qp::QpStatus::kOptimal) {
        result_.certified = false;
        result_.message = "a node QP stopped: " + r.message;
        continue;
      }
      child.x = r.x;
      child.working_set = r.working_set;
      child.qp_objective = r.objective;
    }
    child.bound = Bound(child.qp_objective, lanes_used + option.lane, j);
    if (child.bound >= PruneLevel()) {
      pruned_min_ = std::min(pruned_min_, child.bound);
      continue;
    }
    ++count;
  }
  // Visit in increasing bound; ties keep option order (deterministic).
  std::vector<int>& order = order_[j];
  order.resize(count);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return children[a].bound < children[b].bound; });
  for (int k : order) {
    Child& child = children[k];
    if (child.bound >= PruneLevel()) {
      pruned_min_ = std::min(pruned_min_, child.bound);
      continue;
    }
    if (LimitReached()) {
      pruned_min_ = std::min(pruned_min_, child.bound);  // open node: its bound stays in the proof
      continue;
    }
    const StepOption& option = options[child.option];
    path_[j] = child.option;
    ApplyOption(j, option);
    Dive(j, child.x, child.working_set, child.qp_objective, lanes_used + option.lane);
    RestoreStep(j);
  }
}

}  // namespace overtake::solvers::bnb
