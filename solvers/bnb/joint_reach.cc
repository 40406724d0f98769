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

struct Point {
  double s, u;
};
using Polygon = std::vector<Point>;  // convex, counter-clockwise in (s, u); 1-2 points when degenerate

double Cross(const Point& o, const Point& a, const Point& b) {
  return (a.s - o.s) * (b.u - o.u) - (a.u - o.u) * (b.s - o.s);
}

// Convex hull (Andrew's monotone chain), collinear points dropped.
Polygon Hull(std::vector<Point> points) {
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.s < b.s || (a.s == b.s && a.u < b.u); });
  points.erase(std::unique(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.s == b.s && a.u == b.u; }),
               points.end());
  if (points.size() <= 2) return points;
  Polygon hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

// The part of a convex polygon with a_s s + a_u u <= b (Sutherland–Hodgman for one half-plane).
Polygon Clip(const Polygon& poly, double a_s, double a_u, double b) {
  if (!std::isfinite(b) || poly.empty()) return poly;
  auto value = [&](const Point& p) { return a_s * p.s + a_u * p.u - b; };
  Polygon out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& p = poly[i];
    const Point& q = poly[(i + 1) % n];
    const double vp = value(p), vq = value(q);
    if (vp <= 0) out.push_back(p);
    if ((vp < 0 && vq > 0) || (vp > 0 && vq < 0)) {
      const double t = vp / (vp - vq);
      out.push_back({p.s + t * (q.s - p.s), p.u + t * (q.u - p.u)});
    }
  }
  if (n == 1) return out;  // a point: kept or not
  return out.size() <= 2 ? Hull(out) : out;
}

Polygon ClipToOption(Polygon poly, const StepOption& o, double f, double v_max) {
  poly = Clip(poly, 0.0, 1.0, v_max + kSlack);  // u <= v̄
  poly = Clip(poly, 0.0, -1.0, kSlack);         // u >= 0
  poly = Clip(poly, 1.0, 0.0, o.s_high + kSlack);
  poly = Clip(poly, -1.0, 0.0, -o.s_low + kSlack);
  if (o.lane == formulation::kOncomingLane) {
    poly = Clip(poly, -1.0, f, -o.low + kSlack);  // s - f u >= low
    poly = Clip(poly, 1.0, f, o.high + kSlack);   // s + f u <= high
  }
  return poly;
}

}  // namespace

JointReachReport TightenByJointReach(const formulation::Instance& instance, StepOptions* options) {
  JointReachReport report;
  const int horizon = instance.horizon;
  const double ts = instance.dt, f = options->ego_speed_factor, v_max = instance.limits.v_max;
  const double w_low = instance.limits.a_min * ts, w_high = instance.limits.a_max * ts;
  std::vector<Polygon> previous{Polygon{{instance.ego.s, instance.ego.v}}};
  for (int j = 1; j <= horizon; ++j) {
    // F X(j-1) ⊕ W for the union of the previous step's sets, one polygon per predecessor.
    std::vector<Polygon> advanced;
    advanced.reserve(previous.size());
    for (const Polygon& poly : previous) {
      std::vector<Point> points;
      points.reserve(2 * poly.size());
      for (const Point& p : poly) {
        const Point moved{p.s + ts * p.u, p.u};
        points.push_back({moved.s + 0.5 * ts * w_low, moved.u + w_low});
        points.push_back({moved.s + 0.5 * ts * w_high, moved.u + w_high});
      }
      advanced.push_back(Hull(std::move(points)));
    }
    std::vector<StepOption>& step = options->options[j];
    std::vector<StepOption> kept;
    std::vector<Polygon> current;
    for (StepOption o : step) {
      std::vector<Point> points;
      for (const Polygon& poly : advanced)
        for (const Point& p : ClipToOption(poly, o, f, v_max)) points.push_back(p);
      if (points.empty()) {
        ++report.options_dropped;
        continue;
      }
      Polygon reach = Hull(std::move(points));
      double low = std::numeric_limits<double>::infinity(), high = -low;
      for (const Point& p : reach) low = std::min(low, p.s), high = std::max(high, p.s);
      const double new_low = std::max(o.range_low, low - kSlack), new_high = std::min(o.range_high, high + kSlack);
      if (new_low > o.range_low + 1e-3 || new_high < o.range_high - 1e-3) ++report.ranges_narrowed;
      o.range_low = new_low;
      o.range_high = std::max(new_high, new_low);
      kept.push_back(o);
      current.push_back(std::move(reach));
    }
    step = std::move(kept);
    if (step.empty()) break;  // no plan reaches step j: infeasible (the search reports it)
    previous = std::move(current);
  }
  return report;
}

}  // namespace overtake::solvers::bnb
