#include "solvers/bnb/joint_reach.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace overtake::solvers::bnb {
namespace {

// Widening (m, m/s) of every half-plane of an option and of (C1), so that rounding in the
// clipping never drops a reachable state.
constexpr double kSlack = 1e-7;

constexpr double kInf = std::numeric_limits<double>::infinity();
using Point = ReachPoint;
using Polygon = ReachPolygon;

double Cross(const Point& o, const Point& a, const Point& b) {
  return (a.s - o.s) * (b.u - o.u) - (a.u - o.u) * (b.s - o.s);
}

// Convex hull of `points` (Andrew's monotone chain, collinear points dropped) into `hull`; sorts `points`.
void HullInto(std::vector<Point>* points_in, Polygon* hull) {
  std::vector<Point>& points = *points_in;
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.s < b.s || (a.s == b.s && a.u < b.u); });
  points.erase(std::unique(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.s == b.s && a.u == b.u; }),
               points.end());
  if (points.size() <= 2) {
    hull->assign(points.begin(), points.end());
    return;
  }
  hull->resize(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && Cross((*hull)[k - 2], (*hull)[k - 1], points[i]) <= 0) --k;
    (*hull)[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && Cross((*hull)[k - 2], (*hull)[k - 1], points[i]) <= 0) --k;
    (*hull)[k++] = points[i];
  }
  hull->resize(k - 1);
}

// Cuts `poly` (convex) to a_s s + a_u u <= b (Sutherland–Hodgman for one half-plane), `scratch` its workspace.
void Clip(Polygon* poly, Polygon* scratch, double a_s, double a_u, double b) {
  if (!std::isfinite(b) || poly->empty()) return;
  auto value = [&](const Point& p) { return a_s * p.s + a_u * p.u - b; };
  bool inside = true;
  for (const Point& p : *poly) inside = inside && value(p) <= 0;
  if (inside) return;
  const std::size_t n = poly->size();
  scratch->clear();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& p = (*poly)[i];
    const Point& q = (*poly)[(i + 1) % n];
    const double vp = value(p), vq = value(q);
    if (vp <= 0) scratch->push_back(p);
    if ((vp < 0 && vq > 0) || (vp > 0 && vq < 0)) {
      const double t = vp / (vp - vq);
      scratch->push_back({p.s + t * (q.s - p.s), p.u + t * (q.u - p.u)});
    }
  }
  if (n > 1 && scratch->size() == 2 && scratch->front().s == scratch->back().s && scratch->front().u == scratch->back().u)
    scratch->pop_back();  // a segment cut at one end point
  std::swap(*poly, *scratch);
}

// The part of the convex polygon `in` within option o, (C1) and lo <= s <= hi, into `out`. One
// pass finds the extremes of s, u and s ± f u, so that only the half-planes some vertex violates
// are clipped (and a polygon outside one of them is empty at once).
void ClipToOption(const Polygon& in, const StepOption& o, double f, double v_max, double lo, double hi, Polygon* out,
                  Polygon* scratch) {
  const double s_low = std::max(o.s_low, lo) - kSlack, s_high = std::min(o.s_high, hi) + kSlack;
  const bool oncoming = o.lane == formulation::kOncomingLane;
  double min_s = kInf, max_s = -kInf, min_u = kInf, max_u = -kInf, min_minus = kInf, max_plus = -kInf;
  for (const Point& p : in) {
    min_s = std::min(min_s, p.s), max_s = std::max(max_s, p.s);
    min_u = std::min(min_u, p.u), max_u = std::max(max_u, p.u);
    if (oncoming) min_minus = std::min(min_minus, p.s - f * p.u), max_plus = std::max(max_plus, p.s + f * p.u);
  }
  out->clear();
  const double u_high = v_max + kSlack, u_low = -kSlack;
  const double minus_low = o.low - kSlack, plus_high = o.high + kSlack;
  if (in.empty() || min_s > s_high || max_s < s_low || min_u > u_high || max_u < u_low) return;
  double max_minus = -kInf, min_plus = kInf;
  if (oncoming) {
    for (const Point& p : in) max_minus = std::max(max_minus, p.s - f * p.u), min_plus = std::min(min_plus, p.s + f * p.u);
    if (max_minus < minus_low || min_plus > plus_high) return;
  }
  out->assign(in.begin(), in.end());
  if (max_u > u_high) Clip(out, scratch, 0.0, 1.0, u_high);    // u <= v̄
  if (min_u < u_low) Clip(out, scratch, 0.0, -1.0, -u_low);    // u >= 0
  if (max_s > s_high) Clip(out, scratch, 1.0, 0.0, s_high);
  if (min_s < s_low) Clip(out, scratch, -1.0, 0.0, -s_low);
  if (oncoming) {
    if (min_minus < minus_low) Clip(out, scratch, -1.0, f, -minus_low);  // s - f u >= low
    if (max_plus > plus_high) Clip(out, scratch, 1.0, f, plus_high);     // s + f u <= high
  }
}

// conv(F X ⊕ W) for convex X: F is a shear (it keeps X convex and counter-clockwise), and the
// sum of a convex polygon with the segment [a, b] is the polygon with the edge b - a inserted at
// the vertex that lies furthest right of it and the edge a - b at the one furthest left: the
// vertices from the right one to the left one (counter-clockwise) moved by b, the others by a.
void AdvanceHull(const Polygon& poly, double ts, double w_low, double w_high, std::vector<Point>* points, Polygon* out) {
  const Point a{0.5 * ts * w_low, w_low}, b{0.5 * ts * w_high, w_high};
  const std::size_t n = poly.size();
  if (n <= 2) {
    points->clear();
    for (const Point& p : poly) {
      const Point moved{p.s + ts * p.u, p.u};
      points->push_back({moved.s + a.s, moved.u + a.u});
      points->push_back({moved.s + b.s, moved.u + b.u});
    }
    HullInto(points, out);
    return;
  }
  const Point d{b.s - a.s, b.u - a.u};
  std::size_t right = 0, left = 0;
  double right_value = kInf, left_value = -kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const double moved_s = poly[i].s + ts * poly[i].u;
    const double side = d.s * poly[i].u - d.u * moved_s;  // d × F p: > 0 left of d
    if (side < right_value) right_value = side, right = i;
    if (side > left_value) left_value = side, left = i;
  }
  out->clear();
  auto push = [&](std::size_t i, const Point& shift) {
    out->push_back({poly[i].s + ts * poly[i].u + shift.s, poly[i].u + shift.u});
  };
  push(right, a);
  for (std::size_t i = right;; i = (i + 1) % n) {
    push(i, b);
    if (i == left) break;
  }
  for (std::size_t i = left;; i = (i + 1) % n) {
    if (i == right) break;
    push(i, a);
  }
}

}  // namespace

JointReach::JointReach(const formulation::Instance& instance, const StepOptions& options)
    : instance_(instance), options_(options) {}

ReachPolygon JointReach::Start() const { return ReachPolygon{{instance_.ego.s, instance_.ego.v}}; }

void JointReach::Advance(const ReachPolygon& from, const StepOption& option, double lo, double hi,
                         ReachPolygon* out) {
  const double ts = instance_.dt;
  AdvanceHull(from, ts, instance_.limits.a_min * ts, instance_.limits.a_max * ts, &points_, &clipped_);
  ClipToOption(clipped_, option, options_.ego_speed_factor, instance_.limits.v_max, lo, hi, out, &scratch_);
}

bool JointReach::Propagate(int j, const ReachPolygon& from, std::vector<double>* low, std::vector<double>* high,
                           std::vector<char>* own_lane, std::vector<std::vector<Extent>>* extents) {
  const int horizon = instance_.horizon;
  const double ts = instance_.dt, f = options_.ego_speed_factor, v_max = instance_.limits.v_max;
  const double w_low = instance_.limits.a_min * ts, w_high = instance_.limits.a_max * ts;
  // previous_[0..n_previous) and current_[0..n_current) are the polygons of steps i-1 and i
  // (kept allocated across calls).
  if (previous_.empty()) previous_.resize(1);
  previous_[0] = from;
  std::size_t n_previous = 1;
  for (int i = j + 1; i <= horizon; ++i) {
    if (advanced_.size() < n_previous) advanced_.resize(n_previous);
    double reach_low = kInf, reach_high = -kInf;  // s-extent of F X(i-1) ⊕ W
    for (std::size_t k = 0; k < n_previous; ++k) {
      AdvanceHull(previous_[k], ts, w_low, w_high, &points_, &advanced_[k]);
      for (const Point& p : advanced_[k]) reach_low = std::min(reach_low, p.s), reach_high = std::max(reach_high, p.s);
    }
    const double lo = std::max((*low)[i], reach_low - kSlack), hi = std::min((*high)[i], reach_high + kSlack);
    std::size_t n_current = 0;
    double new_low = kInf, new_high = -kInf;
    bool own = false;
    if (extents != nullptr) (*extents)[i].assign(options_.options[i].size(), Extent{kInf, -kInf, kInf, -kInf});
    for (std::size_t index = 0; index < options_.options[i].size(); ++index) {
      const StepOption& o = options_.options[i][index];
      if (o.range_low > hi || o.range_high < lo) continue;
      points_.clear();
      int sources = 0;  // predecessors that reach the option: with one, its clipped polygon is X(i, k)
      for (std::size_t k = 0; k < n_previous; ++k) {
        ClipToOption(advanced_[k], o, f, v_max, lo, hi, &clipped_, &scratch_);
        if (clipped_.empty()) continue;
        ++sources;
        points_.insert(points_.end(), clipped_.begin(), clipped_.end());
      }
      if (points_.empty()) continue;
      if (current_.size() <= n_current) current_.resize(n_current + 1);
      Polygon& reach = current_[n_current++];
      if (sources == 1)
        reach.assign(points_.begin(), points_.end());
      else
        HullInto(&points_, &reach);
      const Extent e = ExtentOf(reach, f);
      if (extents != nullptr) (*extents)[i][index] = e;
      new_low = std::min(new_low, e.low), new_high = std::max(new_high, e.high);
      own = own || o.lane == formulation::kOwnLane;
    }
    if (n_current == 0) return false;
    (*low)[i] = std::max((*low)[i], new_low - kSlack);
    (*high)[i] = std::min((*high)[i], new_high + kSlack);
    (*own_lane)[i] = own;
    std::swap(previous_, current_);
    n_previous = n_current;
  }
  return true;
}

JointReach::Extent ExtentOf(const ReachPolygon& states, double f) {
  JointReach::Extent e{kInf, -kInf, kInf, -kInf};
  for (const ReachPoint& p : states) {
    e.low = std::min(e.low, p.s), e.high = std::max(e.high, p.s);
    e.minus_low = std::min(e.minus_low, p.s - f * p.u), e.plus_high = std::max(e.plus_high, p.s + f * p.u);
  }
  return e;
}

JointReachReport TightenByJointReach(const formulation::Instance& instance, StepOptions* options) {
  JointReachReport report;
  const int horizon = instance.horizon;
  std::vector<double> low(horizon + 1, -kInf), high(horizon + 1, kInf);
  std::vector<char> own_lane(horizon + 1, 1);
  std::vector<std::vector<JointReach::Extent>> extents(horizon + 1);
  JointReach reach(instance, *options);
  // A step that reaches no option stops the recursion there: it loses every option (the search
  // then proves the instance infeasible) and the later steps keep theirs.
  reach.Propagate(0, reach.Start(), &low, &high, &own_lane, &extents);
  for (int j = 1; j <= horizon; ++j) {
    std::vector<StepOption>& step = options->options[j];
    if (extents[j].size() != step.size()) break;  // not reached by the recursion
    std::vector<StepOption> kept;
    for (std::size_t k = 0; k < step.size(); ++k) {
      StepOption o = step[k];
      const JointReach::Extent e = extents[j][k];
      if (e.low > e.high) {
        ++report.options_dropped;
        continue;
      }
      const double new_low = std::max(o.range_low, e.low - kSlack), new_high = std::min(o.range_high, e.high + kSlack);
      if (new_low > o.range_low + 1e-3 || new_high < o.range_high - 1e-3) ++report.ranges_narrowed;
      o.range_low = new_low;
      o.range_high = std::max(new_high, new_low);
      o.minus_low = std::max(o.minus_low, e.minus_low - kSlack);
      o.plus_high = std::min(o.plus_high, e.plus_high + kSlack);
      kept.push_back(o);
    }
    step = std::move(kept);
    options->minus_low[j] = kInf, options->plus_high[j] = -kInf;
    double range_low = kInf, range_high = -kInf;
    for (const StepOption& o : step) {
      options->minus_low[j] = std::min(options->minus_low[j], o.minus_low);
      options->plus_high[j] = std::max(options->plus_high[j], o.plus_high);
      range_low = std::min(range_low, o.range_low), range_high = std::max(range_high, o.range_high);
    }
    // A bound that every point of the range meets at any speed 0 <= u <= v̄ is no row (the QP
    // would only scan it): s - f u >= minus_low holds when range_low - f v̄ >= minus_low, and
    // s + f u <= plus_high when range_high + f v̄ <= plus_high.
    const double f = options->ego_speed_factor, v_max = instance.limits.v_max;
    for (StepOption& o : step) {
      if (o.range_low - f * v_max >= o.minus_low) o.minus_low = -kInf;
      if (o.range_high + f * v_max <= o.plus_high) o.plus_high = kInf;
    }
    if (range_low - f * v_max >= options->minus_low[j]) options->minus_low[j] = -kInf;
    if (range_high + f * v_max <= options->plus_high[j]) options->plus_high[j] = kInf;
    if (step.empty()) options->minus_low[j] = -kInf, options->plus_high[j] = kInf;
  }
  return report;
}

}  // namespace overtake::solvers::bnb
