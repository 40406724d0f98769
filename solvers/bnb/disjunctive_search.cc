#include "solvers/bnb/disjunctive_search.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace overtake::solvers::bnb {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A parent optimum that meets a child's rows within this (m) is the child's optimum too.
constexpr double kInheritTolerance = 1e-9;
// Rows per step after the H rate rows: R0 = s(j) within the node's position bounds (and the
// chosen option's own-lane gap or interval); R1 = s(j) - f u(j) >= low and
// R2 = s(j) + f u(j) <= high for an oncoming gap, tightened by the option's bounds on s ∓ f u
// from joint_reach.h (its minus_low, plus_high); at an undecided step R1 and R2 hold the step's
// bounds on s ∓ f u (the least minus_low and the largest plus_high of its options).
constexpr int kRowsPerStep = 3;
// Widening (m) of propagated position bounds, so that rounding never cuts a feasible plan.
constexpr double kPropagationSlack = 1e-7;
// A relaxed position within this (m) of an option's range lies in it (FindSplit).
constexpr double kSplitTolerance = 1e-6;

}  // namespace

DisjunctiveSearch::DisjunctiveSearch(const formulation::Instance& instance, const StepOptions& options,
                                     const SearchLimits& limits, QpPath qp)
    : instance_(instance),
      options_(options),
      limits_(limits),
      model_(MakeNodeQp(qp, instance, kRowsPerStep * instance.horizon)),
      joint_(instance, options) {
  const int horizon = instance.horizon;
  children_.resize(horizon + 1);
  order_.resize(horizon + 1);
  speed_row_live_.assign(kRowsPerStep * horizon, 0);
  for (int j = 1; j <= horizon; ++j) {
    children_[j].resize(options_.options[j].size());
    order_[j].reserve(options_.options[j].size());
    const int r = kRowsPerStep * (j - 1);
    model_->SetPositionRow(r, j, 0.0, -kInf, kInf);
    model_->ClearRow(r + 1);
    model_->ClearRow(r + 2);
    SetUndecidedRows(j);
  }
  path_.assign(horizon + 1, -1);
  lane_weight_.assign(horizon + 1, 0.0);
  lane_top_.assign(horizon + 1, 0.0);
}

// For an undecided step i with position bounds L(i) <= s(i) <= U(i), let a_i be the highest
// own-lane position in [L(i), U(i)] (a step without one is forced and counted in Bound).
// Every plan pays γ2 [s(i) > a_i] at step i (above a_i no own-lane option is left), and for
// any λ in [0, γ2 / (U(i) - a_i)]
//   γ2 [s(i) > a_i] >= λ (s(i) - a_i)   on s(i) <= U(i),
// so min over the node's set of  QP(u) + Σ_i λ_i (s_i(u) - a_i)  is a lower bound too: a
// linear cost on the positions, no new variable. λ_i is set where the child's optimum sits above a_i
// (there it gets the oncoming lane for free) and 0 elsewhere.
double DisjunctiveSearch::LaneTermBound(int j, const StepOption* option, const Node& child, const Node& parent) {
  const int horizon = instance_.horizon;
  const double lane_cost = instance_.weights.lane;
  double optimistic = child.bound;  // the λ-QP's value at child.x: an upper limit of what it can prove
  bool any = false;
  // Only the undecided steps carry a λ: a decided step's lane is already counted in lanes_used,
  // so a λ left there by an earlier call (at a deeper node) would charge it twice.
  std::fill(lane_weight_.begin(), lane_weight_.begin() + j + 1, 0.0);
  for (int i = j + 1; i <= horizon; ++i) {
    lane_weight_[i] = 0.0;
    if (child.bounds.oncoming[i]) continue;  // forced by a lane split: already costs γ2 in Bound
    const double bottom = child.bounds.low[i], top = child.bounds.high[i];
    double a = -kInf;
    for (const StepOption& o : options_.options[i])
      if (o.lane == formulation::kOwnLane && o.range_low <= top && o.range_high >= bottom)
        a = std::max(a, std::min(o.range_high, top));
    // No own-lane option in [L(i), U(i)]: the step is forced and already costs γ2 in Bound.
    if (!std::isfinite(a) || !std::isfinite(top) || top - a < 1e-6) continue;
    const double s = model_->Position(i, child.x);
    if (s <= a) continue;
    lane_weight_[i] = lane_cost / (top - a);
    lane_top_[i] = a;
    optimistic += lane_weight_[i] * (s - a);
    any = true;
  }
  if (!any || optimistic < PruneLevel()) return -kInf;

  // Objective + Σ_i λ_i s(i) (the node QP's position costs), constant -Σ_i λ_i a_i.
  double constant = 0.0;
  for (int m = 1; m <= horizon; ++m) constant -= lane_weight_[m] * lane_top_[m];
  model_->SetPositionCosts(lane_weight_);
  SetChildRows(j, option, child.bounds);
  const NodeQpResult& r = SolveQp(&child.working_set);
  SetParentRows(j, option, parent.bounds);
  model_->ClearPositionCosts();  // a second QP at the same node: it does not count as a node
  if (r.status == qp::QpStatus::kInfeasible) return kInf;
  if (r.status != qp::QpStatus::kOptimal) return -kInf;  // no bound from it; the usual one stands
  return Bound(r.objective + constant, child.lanes_used, child.bounds.forced_after);
}

bool DisjunctiveSearch::Snap(int i, bool oncoming_only, double lo, double hi, double* low, double* high,
                             bool* own_lane) const {
  *low = kInf, *high = -kInf;
  *own_lane = false;
  for (const StepOption& o : options_.options[i]) {
    if (oncoming_only && o.lane == formulation::kOwnLane) continue;
    if (o.range_low > hi + kPropagationSlack || o.range_high < lo - kPropagationSlack) continue;
    *low = std::min(*low, std::max(o.range_low, lo));
    *high = std::max(*high, std::min(o.range_high, hi));
    *own_lane = *own_lane || o.lane == formulation::kOwnLane;
  }
  return *low <= *high + kPropagationSlack;
}

bool DisjunctiveSearch::Narrow(int j, const StepOption& option, const ReachPolygon& from, Bounds* b,
                               ReachPolygon* reach) {
  const int horizon = instance_.horizon;
  b->low[j] = std::max(b->low[j], option.range_low - kPropagationSlack);
  b->high[j] = std::min(b->high[j], option.range_high + kPropagationSlack);
  if (b->low[j] > b->high[j]) return false;
  if (!SweepForward(j + 1, b)) return false;  // no option qualified
  // The states (s(j), u(j)) of the node's own path (joint_reach.h): every plan below the node
  // has x(j) in conv(F X(j-1) ⊕ W) ∩ O(j, option) for the parent's states X(j-1), so an empty
  // set proves the node empty and its positions bound s(j).
  if (j == 0) {
    *reach = joint_.Start();
  } else {
    joint_.Advance(from, option, b->low[j], b->high[j], reach);
    if (reach->empty()) return false;
    const JointReach::Extent e = ExtentOf(*reach, options_.ego_speed_factor);
    b->low[j] = std::max(b->low[j], e.low - kPropagationSlack);
    b->high[j] = std::min(b->high[j], e.high + kPropagationSlack);
    b->minus_low = e.minus_low - kPropagationSlack;
    b->plus_high = e.plus_high + kPropagationSlack;
  }
  // Backward too, so that a later step's narrow options (the pass problem's place ahead of the
  // leader at H) move the steps before it (beside the leader: forced into the oncoming lane).
  if (!SweepBackward(j + 1, b)) return false;
  if (j >= 1 && j < horizon) {  // the chosen option's own step (step 0 is fixed)
    b->low[j] = std::max(b->low[j], b->low[j + 1] - options_.advance_max[j + 1]);
    b->high[j] = std::min(b->high[j], b->high[j + 1] - options_.advance_min[j + 1]);
    if (b->low[j] > b->high[j] + kPropagationSlack) return false;
  }
  Recount(j, b);
  return true;
}

// Forward: s(i) in [L(i-1) + advance_min(i), U(i-1) + advance_max(i)], i = from..H.
bool DisjunctiveSearch::SweepForward(int from, Bounds* b) const {
  for (int i = from; i <= instance_.horizon; ++i)
    if (!Tighten(i, b->low[i - 1] + options_.advance_min[i], b->high[i - 1] + options_.advance_max[i], b)) return false;
  return true;
}

// Backward: s(i) in [L(i+1) - advance_max(i+1), U(i+1) - advance_min(i+1)], i = H-1 down to `to`.
bool DisjunctiveSearch::SweepBackward(int to, Bounds* b) const {
  for (int i = instance_.horizon - 1; i >= to; --i)
    if (!Tighten(i, b->low[i + 1] - options_.advance_max[i + 1], b->high[i + 1] - options_.advance_min[i + 1], b))
      return false;
  return true;
}

bool DisjunctiveSearch::Tighten(int i, double lo, double hi, Bounds* b) const {
  double low = 0.0, high = 0.0;
  bool own_lane = false;
  if (!Snap(i, b->oncoming[i], std::max(b->low[i], lo), std::min(b->high[i], hi), &low, &high, &own_lane)) return false;
  b->low[i] = std::max(b->low[i], low - kPropagationSlack);
  b->high[i] = std::min(b->high[i], high + kPropagationSlack);
  return true;
}

void DisjunctiveSearch::Recount(int depth, Bounds* b) const {
  double low = 0.0, high = 0.0;
  bool own_lane = false;
  b->forced_after = 0;
  for (int i = depth + 1; i <= instance_.horizon; ++i) {
    Snap(i, b->oncoming[i], b->low[i], b->high[i], &low, &high, &own_lane);
    b->forced_after += own_lane ? 0 : 1;
    UndecidedSpeedBounds(i, *b, &b->speed_low[i], &b->speed_high[i]);
  }
}

void DisjunctiveSearch::SetSpeedRows(int i, double minus_low, double plus_high) {
  const int r = kRowsPerStep * (i - 1);
  const double f = options_.ego_speed_factor;
  // A live row (its coefficients in place) only gets new bounds.
  auto set = [&](int row, double coeff, double lower, double upper, bool finite) {
    char& live = speed_row_live_[row];
    if (!finite) {
      if (live) model_->ClearRow(row);
      live = 0;
    } else if (live) {
      model_->SetPositionRowBounds(row, lower, upper);
    } else {
      model_->SetPositionRow(row, i, coeff, lower, upper);
      live = 1;
    }
  };
  set(r + 1, -f, minus_low, kInf, std::isfinite(minus_low));
  set(r + 2, f, -kInf, plus_high, std::isfinite(plus_high));
}

void DisjunctiveSearch::SetUndecidedRows(int i) { SetSpeedRows(i, options_.minus_low[i], options_.plus_high[i]); }

void DisjunctiveSearch::SetRows(int j, const StepOption* option, const Bounds& b) {
  const int horizon = instance_.horizon;
  if (option != nullptr) {
    const int r = kRowsPerStep * (j - 1);
    model_->SetPositionRowBounds(r, std::max(option->s_low, b.low[j]), std::min(option->s_high, b.high[j]));
    // (C4) of an oncoming option, and the option's own bounds on s ∓ f u (joint_reach.h).
    const bool oncoming = option->lane == formulation::kOncomingLane;
    SetSpeedRows(j, std::max({oncoming ? option->low : -kInf, option->minus_low, b.minus_low}),
                 std::min({oncoming ? option->high : kInf, option->plus_high, b.plus_high}));
  }
  for (int i = option != nullptr ? j + 1 : std::max(j, 1); i <= horizon; ++i) {
    const int r = kRowsPerStep * (i - 1);
    model_->SetPositionRowBounds(r, b.low[i], b.high[i]);
    SetSpeedRows(i, b.speed_low[i], b.speed_high[i]);
  }
}

void DisjunctiveSearch::UndecidedSpeedBounds(int i, const Bounds& b, double* minus_low, double* plus_high) const {
  // Over the options within [L(i), U(i)]: the least of their bounds on s - f u and the largest
  // on s + f u, each option's at least as tight as its clipped range and 0 <= u <= v̄ imply (an
  // option without a row of its own is bounded by them).
  const double fv = options_.ego_speed_factor * instance_.limits.v_max;
  const double lo = b.low[i], hi = b.high[i];
  *minus_low = kInf, *plus_high = -kInf;
  for (const StepOption& o : options_.options[i]) {
    if (b.oncoming[i] && o.lane == formulation::kOwnLane) continue;
    if (o.range_low > hi + kPropagationSlack || o.range_high < lo - kPropagationSlack) continue;
    const bool oncoming = o.lane == formulation::kOncomingLane;
    *minus_low = std::min(*minus_low, std::max({oncoming ? o.low : -kInf, o.minus_low, std::max(o.range_low, lo) - fv}));
    *plus_high = std::max(*plus_high, std::min({oncoming ? o.high : kInf, o.plus_high, std::min(o.range_high, hi) + fv}));
  }
  if (*minus_low > *plus_high) {  // no option (never after Snap): the step's rows
    *minus_low = options_.minus_low[i], *plus_high = options_.plus_high[i];
    return;
  }
  // Rows that the position bounds and 0 <= u <= v̄ imply are left out.
  if (*minus_low <= lo - fv) *minus_low = -kInf;
  if (*plus_high >= hi + fv) *plus_high = kInf;
}

bool DisjunctiveSearch::Satisfies(int j, const StepOption& option, const Bounds& b, const Eigen::VectorXd& x) const {
  const double s = model_->Position(j, x);
  if (s < std::max(option.s_low, b.low[j]) - kInheritTolerance ||
      s > std::min(option.s_high, b.high[j]) + kInheritTolerance)
    return false;
  const double fu = options_.ego_speed_factor * x(j - 1);
  if (s - fu < std::max(option.minus_low, b.minus_low) - kInheritTolerance ||
      s + fu > std::min(option.plus_high, b.plus_high) + kInheritTolerance)
    return false;
  if (option.lane == formulation::kOncomingLane) {
    if (s - fu < option.low - kInheritTolerance || s + fu > option.high + kInheritTolerance) return false;
  }
  return WithinBounds(j, b, x);
}

const NodeQpResult& DisjunctiveSearch::SolveQp(const qp::WorkingSet* warm_start) {
  const NodeQpResult& r = model_->Solve(warm_start);
  ++result_.stats.qps_solved;
  result_.stats.qp_iterations += r.iterations;
  return r;
}

double DisjunctiveSearch::Bound(double qp_objective, int lanes_used, int forced_after) const {
  return qp_objective + model_->constant() + instance_.weights.lane * (lanes_used + forced_after);
}

double DisjunctiveSearch::PruneLevel() const {
  return result_.has_plan ? limits_.PruneLevel(result_.objective) : kInf;
}

bool DisjunctiveSearch::LimitReached() {
  if (!stopped_ && (result_.stats.nodes_explored >= limits_.node_limit || deadline_->Expired())) stopped_ = true;
  return stopped_;
}

SearchResult DisjunctiveSearch::Run(const Deadline& deadline, const formulation::Plan* incumbent,
                                    double incumbent_objective) {
  const int horizon = instance_.horizon;
  deadline_ = &deadline;
  result_ = SearchResult{};
  pruned_min_ = kInf;
  stopped_ = false;
  if (incumbent != nullptr) {
    result_.has_plan = true;
    result_.plan = *incumbent;
    result_.objective = incumbent_objective;
    result_.stats.first_incumbent_ms = 0.0;
  }
  auto proven_infeasible = [&](std::string why) {
    result_.complete = true;
    result_.bound = kInf;
    result_.message = std::move(why);
    return result_;
  };
  for (int j = 1; j <= horizon; ++j)
    if (options_.options[j].empty())
      return proven_infeasible("step " + std::to_string(j) + " has no reachable position outside every safety interval");

  Node root;
  root.bounds.low.assign(horizon + 1, -kInf);
  root.bounds.high.assign(horizon + 1, kInf);
  root.bounds.oncoming.assign(horizon + 1, 0);
  root.bounds.speed_low.assign(horizon + 1, -kInf);
  root.bounds.speed_high.assign(horizon + 1, kInf);
  root.bounds.low[0] = root.bounds.high[0] = instance_.ego.s;
  // Step 0 is the fixed start: an option spanning every position lets Narrow propagate from it.
  const StepOption start{formulation::kOwnLane, -kInf, kInf, -kInf, kInf, instance_.ego.s, instance_.ego.s};
  if (!Narrow(0, start, ReachPolygon{}, &root.bounds, &root.reach)) return proven_infeasible("the reachable positions leave every option of some step");
  SetRows(1, nullptr, root.bounds);
  const NodeQpResult& relaxation = SolveQp(nullptr);
  ++result_.stats.nodes_explored;
  if (relaxation.status == qp::QpStatus::kInfeasible) return proven_infeasible("the root relaxation is infeasible");
  if (relaxation.status != qp::QpStatus::kOptimal) {
    result_.certified = false;
    result_.message = "root QP: " + relaxation.message;
    return result_;
  }
  root.x = relaxation.x;
  root.working_set = relaxation.working_set;
  root.qp_objective = relaxation.objective;
  root.bound = Bound(root.qp_objective, 0, root.bounds.forced_after);
  result_.stats.root_bound = root.bound;
  Dive(0, root);

  result_.complete = !stopped_;
  // Every node was explored or cut off at a bound >= pruned_min_ (or, when stopped, still open).
  result_.bound = std::min(pruned_min_, result_.has_plan ? result_.objective : kInf);
  return result_;
}

bool DisjunctiveSearch::FindSplit(int depth, const Node& node, SplitPoint* split) const {
  double best = -kInf;
  for (int i = depth + 2; i <= instance_.horizon; ++i) {
    const double s = model_->Position(i, node.x), lo = node.bounds.low[i], hi = node.bounds.high[i];
    const bool only_oncoming = node.bounds.oncoming[i];
    double any_below = -kInf, any_above = kInf, own_below = -kInf, own_above = kInf;
    bool in_any = false, in_own = false, own_left = false;
    for (const StepOption& o : options_.options[i]) {
      if (only_oncoming && o.lane == formulation::kOwnLane) continue;
      const double from = std::max(o.range_low, lo), to = std::min(o.range_high, hi);
      if (from > to + kPropagationSlack) continue;
      const bool own = o.lane == formulation::kOwnLane;
      own_left = own_left || own;
      if (s >= from - kSplitTolerance && s <= to + kSplitTolerance) {
        in_any = true;
        in_own = in_own || own;
        continue;
      }
      if (to < s) any_below = std::max(any_below, to), own_below = own ? std::max(own_below, to) : own_below;
      if (from > s) any_above = std::min(any_above, from), own_above = own ? std::min(own_above, from) : own_above;
    }
    if (in_own) continue;
    SplitPoint candidate;
    candidate.step = i;
    if (!in_any) {
      if (!std::isfinite(any_below) || !std::isfinite(any_above)) continue;
      candidate.lane = false, candidate.below = any_below, candidate.above = any_above;
    } else {
      if (!own_left) continue;  // no own-lane option left: forced, already charged
      candidate.lane = true, candidate.below = own_below, candidate.above = own_above;
    }
    const double score = std::min(s - candidate.below, candidate.above - s);
    if (score > best) best = score, *split = candidate;
  }
  return std::isfinite(best);
}

bool DisjunctiveSearch::Repropagate(int depth, int from, Bounds* b) {
  if (!Tighten(from, -kInf, kInf, b) || !SweepForward(from + 1, b) || !SweepBackward(depth + 1, b)) return false;
  Recount(depth, b);
  return true;
}

bool DisjunctiveSearch::Evaluate(int j, const StepOption* option, const Node& parent, Node* c) {
  ++result_.stats.nodes_explored;
  // The child's QP optimum is at least the parent's: its lane terms alone may prune it.
  c->bound = Bound(parent.qp_objective, c->lanes_used, c->bounds.forced_after);
  if (c->bound >= PruneLevel()) {
    pruned_min_ = std::min(pruned_min_, c->bound);
    return false;
  }
  const bool inherits = option != nullptr ? Satisfies(j, *option, c->bounds, parent.x) : WithinBounds(j, c->bounds, parent.x);
  if (inherits) {
    ++result_.stats.nodes_inherited;
    c->x = parent.x;
    c->working_set = parent.working_set;
    c->qp_objective = parent.qp_objective;
  } else {
    SetChildRows(j, option, c->bounds);
    const NodeQpResult& r = SolveQp(&parent.working_set);
    SetParentRows(j, option, parent.bounds);
    if (r.status == qp::QpStatus::kInfeasible) return false;
    if (r.status != qp::QpStatus::kOptimal) {
      result_.certified = false;
      result_.message = "a node QP stopped: " + r.message;
      return false;
    }
    c->x = r.x;
    c->working_set = r.working_set;
    c->qp_objective = r.objective;
  }
  c->bound = Bound(c->qp_objective, c->lanes_used, c->bounds.forced_after);
  if (c->bound < PruneLevel()) c->bound = std::max(c->bound, LaneTermBound(j, option, *c, parent));
  if (c->bound >= PruneLevel()) {
    pruned_min_ = std::min(pruned_min_, c->bound);
    return false;
  }
  return true;
}

void DisjunctiveSearch::SetChildRows(int j, const StepOption* option, const Bounds& bounds) {
  if (option != nullptr)
    SetRows(j, option, bounds);
  else
    SetRows(j + 1, nullptr, bounds);
}

void DisjunctiveSearch::SetParentRows(int j, const StepOption* option, const Bounds& bounds) {
  SetRows(option != nullptr ? j : j + 1, nullptr, bounds);
}

// A node's relaxation holds s(i) of an undecided step i only to the hull [L(i), U(i)] of the
// step's options, and charges γ2 D(i) only where every option left is in the oncoming lane. So
// its optimum may sit in a hole between options (no plan there), or beside a vehicle in the
// oncoming lane at no lane cost although the step still has own-lane options (every plan there
// pays γ2). Split cuts that point off at the step where it lies deepest:
//   hole (b, a) with no option's range meeting it: s(i) <= b  |  s(i) >= a;
//   lane stretch (b, a) with no own-lane option meeting it (b, a: the nearest own-lane ends):
//     s(i) <= b  |  s(i) >= a  |  b <= s(i) <= a in the oncoming lane (Bounds::oncoming: only
//     the step's oncoming options stay, the step counts as forced, γ2, and its rows on s ∓ f u
//     are those of its oncoming options).
// Every plan below the node lies in one part: its s(i) lies in an option, and an option is
// entirely below s(i) or entirely above it (none contains it); a plan in the own lane at step i is
// in an own-lane gap, so at most b or at least a. The parts keep the node's depth and its path;
// each propagates its new bounds of step i (Repropagate), may be empty, and gets its QP (warm from
// the node's) unless the node's optimum meets its rows. The position branching ends: every split
// removes from [L(i), U(i)] the point s(i) with an open interval around it, or fixes the lane, and
// a step has finitely many options. Splitting before branching on step depth + 1 orders the
// search by what the relaxation gets wrong rather than by time: on dense/hard the QPs fell from
// 65 362 to 2822 (docs/decisions/qp.md, "Split where the relaxation is wrong").
bool DisjunctiveSearch::Split(int depth, const Node& node) {
  SplitPoint split;
  if (!FindSplit(depth, node, &split)) return false;
  const int step = split.step;
  // Parts: s(step) <= below, s(step) >= above, and for a lane split the plans in the oncoming
  // lane at the step in between (every own-lane position of the step is <= below or >= above).
  Node parts[3];
  bool open[3] = {false, false, false};
  const int count = split.lane ? 3 : 2;
  for (int side = 0; side < count; ++side) {
    if (LimitReached()) {
      pruned_min_ = std::min(pruned_min_, node.bound);
      break;
    }
    Node& c = parts[side];
    c.bounds = node.bounds;
    c.reach = node.reach;
    c.lanes_used = node.lanes_used;
    if (side == 0) {
      if (!std::isfinite(split.below)) continue;
      c.bounds.high[step] = std::min(c.bounds.high[step], split.below + kPropagationSlack);
    } else if (side == 1) {
      if (!std::isfinite(split.above)) continue;
      c.bounds.low[step] = std::max(c.bounds.low[step], split.above - kPropagationSlack);
    } else {
      c.bounds.low[step] = std::max(c.bounds.low[step], split.below - kPropagationSlack);
      c.bounds.high[step] = std::min(c.bounds.high[step], split.above + kPropagationSlack);
      c.bounds.oncoming[step] = 1;
    }
    if (!Repropagate(depth, step, &c.bounds)) continue;
    open[side] = Evaluate(depth, nullptr, node, &c);
  }
  int order[3] = {0, 1, 2};
  std::stable_sort(order, order + count, [&](int a, int b) {
    return open[a] != open[b] ? open[a] : open[a] && parts[a].bound < parts[b].bound;
  });
  for (int k = 0; k < count; ++k) {
    const int side = order[k];
    if (!open[side]) continue;
    const Node& c = parts[side];
    if (c.bound >= PruneLevel() || LimitReached()) {
      pruned_min_ = std::min(pruned_min_, c.bound);
      continue;
    }
    SetChildRows(depth, nullptr, c.bounds);
    Dive(depth, c);
    SetParentRows(depth, nullptr, node.bounds);
  }
  return true;
}

bool DisjunctiveSearch::WithinBounds(int depth, const Bounds& b, const Eigen::VectorXd& x) const {
  for (int i = depth + 1; i <= instance_.horizon; ++i) {
    const double si = model_->Position(i, x), fu = options_.ego_speed_factor * x(i - 1);
    if (si < b.low[i] - kInheritTolerance || si > b.high[i] + kInheritTolerance) return false;
    if (si - fu < b.speed_low[i] - kInheritTolerance || si + fu > b.speed_high[i] + kInheritTolerance) return false;
  }
  return true;
}

// The relaxation's u is a plan of the problem whenever every step's position meets (C3) in some
// own-lane gap or (C4) in some oncoming gap (the decided steps do by their rows); its objective
// is the QP's value plus γ2 per oncoming step. It is the node's bound when the lanes of the plan
// are the ones Bound charges, so a node often proves itself optimal before any branching.
void DisjunctiveSearch::TryRelaxationPlan(int depth, const Node& node) {
  const int horizon = instance_.horizon;
  const double f = options_.ego_speed_factor;
  int oncoming = 0;
  lanes_.resize(horizon);
  for (int j = 1; j <= depth; ++j) lanes_[j - 1] = options_.options[j][path_[j]].lane;
  for (int i = depth + 1; i <= horizon; ++i) {
    const double s = model_->Position(i, node.x), fu = f * node.x(i - 1);
    int lane = -1;
    for (const StepOption& o : options_.options[i]) {
      if (o.lane == formulation::kOwnLane) {
        if (s >= o.s_low - kInheritTolerance && s <= o.s_high + kInheritTolerance) {
          lane = formulation::kOwnLane;
          break;
        }
      } else if (lane < 0 && s - fu >= o.low - kInheritTolerance && s + fu <= o.high + kInheritTolerance) {
        lane = formulation::kOncomingLane;
      }
    }
    if (lane < 0) return;  // (C3) and (C4) both fail at step i
    lanes_[i - 1] = lane;
    oncoming += lane;
  }
  const double objective = Bound(node.qp_objective, node.lanes_used + oncoming, 0);
  if (result_.has_plan && objective >= result_.objective) return;
  if (!result_.has_plan) result_.stats.first_incumbent_ms = deadline_->ElapsedMs();
  result_.has_plan = true;
  result_.objective = objective;
  result_.plan.u.assign(node.x.data(), node.x.data() + horizon);
  result_.plan.lane = lanes_;
}

void DisjunctiveSearch::Dive(int depth, const Node& node) {
  const int horizon = instance_.horizon;
  if (depth == horizon) {
    if (!result_.has_plan || node.bound < result_.objective) {
      if (!result_.has_plan) result_.stats.first_incumbent_ms = deadline_->ElapsedMs();
      result_.has_plan = true;
      result_.objective = node.bound;
      result_.plan.u.assign(node.x.data(), node.x.data() + horizon);
      result_.plan.lane.resize(horizon);
      for (int j = 1; j <= horizon; ++j) result_.plan.lane[j - 1] = options_.options[j][path_[j]].lane;
    }
    return;
  }
  TryRelaxationPlan(depth, node);
  if (Split(depth, node)) return;
  const int j = depth + 1;
  const std::vector<StepOption>& options = options_.options[j];
  std::vector<Child>& children = children_[j];
  int count = 0;
  for (int o = 0; o < static_cast<int>(options.size()); ++o) {
    if (LimitReached()) {
      // Children not evaluated stay open; the parent's bound covers them.
      pruned_min_ = std::min(pruned_min_, node.bound);
      break;
    }
    const StepOption& option = options[o];
    if (node.bounds.oncoming[j] && option.lane == formulation::kOwnLane) continue;  // a lane split's part
    Child& child = children[count];
    child.option = o;
    Node& c = child.node;
    c.bounds = node.bounds;
    if (!Narrow(j, option, node.reach, &c.bounds, &c.reach)) continue;  // no plan below: pruned without a QP
    c.lanes_used = node.lanes_used + option.lane;
    if (!Evaluate(j, &option, node, &c)) continue;
    ++count;
  }
  // Visit in increasing bound; ties keep option order (deterministic).
  std::vector<int>& order = order_[j];
  order.resize(count);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return children[a].node.bound < children[b].node.bound; });
  for (int k : order) {
    const Child& child = children[k];
    if (child.node.bound >= PruneLevel() || LimitReached()) {
      pruned_min_ = std::min(pruned_min_, child.node.bound);  // cut off, or left open by a limit
      continue;
    }
    path_[j] = child.option;
    SetRows(j, &options[child.option], child.node.bounds);
    Dive(j, child.node);
    SetRows(j, nullptr, node.bounds);
  }
}

}  // namespace overtake::solvers::bnb
