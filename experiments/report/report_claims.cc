#include "experiments/report/report_claims.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "experiments/report/paper_reference.h"
#include "experiments/report/run_metrics.h"
#include "experiments/sweep/toml_text.h"

namespace overtake::experiments {
namespace {

std::string Num(double x, const char* format = "%.3g") {
  if (std::isnan(x)) return "–";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

std::string Percent(double x) { return std::isnan(x) ? "–" : Num(100 * x, "%.0f") + " %"; }

const char* Verdict(bool holds) { return holds ? "**holds**" : "**does not hold**"; }

// The groups by (x value, mode) when the grid is cav.mode x one x axis (other axes with one
// value); `x_key` names the axis; empty when the grid is not of that shape.
struct ModeGrid {
  std::string x_key;
  std::map<double, std::map<std::string, const SeedGroup*>> at;  // x -> mode -> group
};

ModeGrid GroupByModeAndX(const SeedAggregate& a) {
  ModeGrid grid;
  std::size_t mode = a.axes.size(), x = a.axes.size();
  for (std::size_t k = 0; k < a.axes.size(); ++k) {
    if (a.axes[k].key == "cav.mode") mode = k;
    else if ((a.axes[k].key == "traffic.flow" || a.axes[k].key == "traffic.penetration") && x == a.axes.size()) x = k;
    else if (a.axes[k].values.size() > 1) return {};
  }
  if (mode == a.axes.size() || x == a.axes.size()) return {};
  grid.x_key = a.axes[x].key;
  for (const SeedGroup& g : a.groups)
    grid.at[std::strtod(g.values[x].value.c_str(), nullptr)][DisplayText(g.values[mode].value)] = &g;
  return grid;
}

double Mean(const SeedGroup* g, const char* metric) { return g ? g->metrics[MetricIndex(metric)].mean : NAN; }

bool Between(double low, double mid, double high) { return std::fmin(low, high) <= mid && mid <= std::fmax(low, high); }

}  // namespace

std::string ClaimsMarkdown(const SeedAggregate& aggregate, double control_period_ms) {
  std::ostringstream md;
  md << "## Claims checked on the data\n\n";
  // Collisions and solve times need no particular grid.
  double collisions = 0, worst_p99 = 0, mean_sum = 0;
  int mpc_points = 0;
  for (const SeedGroup& g : aggregate.groups) {
    const double c = Mean(&g, "cav_collisions"), p99 = Mean(&g, "solve_p99_ms"), mean = Mean(&g, "solve_mean_ms");
    if (std::isnan(mean)) continue;  // a baseline point (sumo-lc2013, no-overtake): no solves
    if (!std::isnan(c)) collisions += c * g.runs;
    ++mpc_points;
    mean_sum += mean;
    worst_p99 = std::fmax(worst_p99, p99);
  }
  md << "- Zero collisions involving a CAV in the MPC modes: " << Verdict(collisions == 0) << " ("
     << Num(collisions, "%.0f") << " in all their runs).\n";
  if (mpc_points > 0) {
    const double mean = mean_sum / mpc_points;
    md << "- Solve time within the " << Num(control_period_ms, "%.0f") << " ms control period: "
       << Verdict(worst_p99 < control_period_ms) << " (largest p99 of a point " << Num(worst_p99) << " ms); mean "
       << Num(mean) << " ms over the points, " << Num(kPaperMeanSolveMs / mean, "%.0f")
       << "x below the paper's " << Num(kPaperMeanSolveMs, "%.2f") << " ms.\n";
  }
  const ModeGrid grid = GroupByModeAndX(aggregate);
  if (grid.x_key.empty()) {
    md << "- The mode claims (cooperative between single and global; its gain over single) are not checked: "
          "they need a grid of cav.mode over traffic.flow or traffic.penetration.\n";
    return md.str();
  }
  // Per metric: the points where the order holds, where it does not, and where a mode has no
  // value (a success ratio without attempts), so that a verdict never rests on unchecked points.
  struct Order {
    const char* metric;
    const char* title;
    int held = 0;
    std::vector<std::string> fails, unchecked;
  };
  std::vector<Order> orders{{"success_ratio", "success ratio", 0, {}, {}},
                            {"successes_per_cav", "successes per CAV", 0, {}, {}},
                            {"attempts_per_cav", "attempts per CAV", 0, {}, {}}};
  double success_gain = 0, attempt_gain = 0;
  int gains = 0, points = 0;
  // Successes per CAV of cooperative above single's with their 95 % intervals apart (ShownBand).
  int apart = 0;
  std::vector<std::string> not_apart;
  for (const auto& [x, modes] : grid.at) {
    // An init-capture: clang before 16 cannot capture a structured binding (C++20 P1091).
    auto mode = [&at = modes](const char* m) { auto it = at.find(m); return it == at.end() ? nullptr : it->second; };
    const SeedGroup *single = mode("single"), *coop = mode("cooperative"), *global = mode("global");
    if (!single || !coop || !global) continue;
    ++points;
    for (Order& order : orders) {
      const double a = Mean(single, order.metric), b = Mean(coop, order.metric), c = Mean(global, order.metric);
      if (std::isnan(a) || std::isnan(b) || std::isnan(c)) {
        order.unchecked.push_back(Num(x, "%g"));
      } else if (Between(a, b, c)) {
        ++order.held;
      } else {
        order.fails.push_back(Num(x, "%g") + " (single " + Num(a) + ", cooperative " + Num(b) + ", global " + Num(c) + ")");
      }
    }
    const Band b_single = ShownBand(single->metrics[MetricIndex("successes_per_cav")]);
    const Band b_coop = ShownBand(coop->metrics[MetricIndex("successes_per_cav")]);
    if (b_coop.lo > b_single.hi) ++apart;
    else not_apart.push_back(Num(x, "%g") + " (single [" + Num(b_single.lo) + ", " + Num(b_single.hi) +
                             "], cooperative [" + Num(b_coop.lo) + ", " + Num(b_coop.hi) + "])");
    const double s_single = Mean(single, "successes_per_cav"), s_coop = Mean(coop, "successes_per_cav");
    const double f_single = Mean(single, "attempts_per_cav") - s_single, f_coop = Mean(coop, "attempts_per_cav") - s_coop;
    if (s_single > 0 && f_single > 0) {
      success_gain += s_coop / s_single - 1;
      attempt_gain += 1 - f_coop / f_single;
      ++gains;
    }
  }
  if (points == 0) {
    md << "- The mode claims are not checked: the grid lacks single, cooperative or global.\n";
    return md.str();
  }
  for (const Order& order : orders) {
    md << "- At every " << grid.x_key << ", cooperative lies between single and global in " << order.title << ": ";
    if (order.held + order.fails.size() == 0) {
      md << "**not checked** (at every point a mode made no attempts)\n";
      continue;
    }
    md << Verdict(order.fails.empty()) << " (holds at " << order.held << " of " << points << " points";
    if (!order.fails.empty()) {
      md << "; not at:";
      for (std::size_t k = 0; k < order.fails.size(); ++k) md << (k ? "; " : " ") << order.fails[k];
    }
    if (!order.unchecked.empty()) {
      md << "; not checked at";
      for (const std::string& f : order.unchecked) md << " " << f;
      md << ": a mode made no attempts";
    }
    md << ")\n";
  }
  md << "- At every " << grid.x_key << ", cooperative makes more successful overtakes per CAV than single, with "
     << "the 95 % intervals apart: " << Verdict(not_apart.empty()) << " (at " << apart << " of " << points << " points";
  for (std::size_t k = 0; k < not_apart.size(); ++k) md << (k ? "; " : "; not at: ") << not_apart[k];
  md << ")\n";
  if (gains == 0) {
    md << "- The gain of cooperative over single is not measured as a ratio: single has no successes or no "
          "failed attempts at any point (the paper: around " << Percent(kPaperCooperativeGain) << ").\n";
  } else {
    success_gain /= gains;
    attempt_gain /= gains;
    md << "- Cooperative over single (mean over " << gains << " points): " << Percent(success_gain)
       << " more successful overtakes per CAV and " << Percent(attempt_gain)
       << " fewer failed attempts per CAV; the paper: around " << Percent(kPaperCooperativeGain) << " in both: "
       << Verdict(success_gain >= kPaperCooperativeGain / 2 && attempt_gain >= kPaperCooperativeGain / 2)
       << " (read as: at least half the paper's gain in both).\n";
  }
  return md.str();
}

}  // namespace overtake::experiments
