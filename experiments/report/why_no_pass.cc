#include "experiments/report/why_no_pass.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "experiments/report/run_metrics.h"
#include "experiments/sweep/toml_text.h"

namespace overtake::experiments {
namespace {

// mean over the seeds of metric `name` in `g` (NaN when no seed has it).
double MeanOf(const SeedGroup& g, const char* name) {
  const SeedStatistics& s = g.metrics[MetricIndex(name)];
  return s.n > 0 ? s.mean : std::nan("");
}

std::string Text(const char* format, double x) {
  if (std::isnan(x)) return "–";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

}  // namespace

std::string WhyNoPassMarkdown(const SeedAggregate& aggregate) {
  std::ostringstream md;
  bool any = false;
  for (const SeedGroup& g : aggregate.groups) any = any || MeanOf(g, "pass_decisions") > 0;
  if (!any) return "";
  md << "## Why no pass\n\nAt every decision of a CAV behind a same-direction own-lane leader slower than "
     << "v̄ - 1 m/s (measured window): decisions per run, then their shares (means over the seeds of "
     << "per-run counts, so pooled): no pass problem because an overtaker comes (yield), pass problem "
     << "infeasible, left without a plan by a limit, planned but not better than staying, planned but its "
     << "first step left no safe exit (`control.pass_rule = contingency`), applied; and "
     << "the sight distance at those decisions (m; mean over seeds of each run's 10th, 50th, 90th "
     << "percentile; global mode: the road to its end); where sampled (`sim.sight_needed_every`), the "
     << "sight the pass needs (median, against one unseen vehicle at the speed limit, by bisection on "
     << "the pass problem) and the shares of sampled decisions that no sight would let pass: blocked by the "
     << "known oncoming vehicles (feasible without them), or by the own lane (the queue, the gaps to return "
     << "into, the horizon).\n\n|";
  for (const std::string& label : aggregate.labels) md << " " << label << " |";
  md << " decisions/run | yield | infeasible | unsolved | not chosen | no exit | applied | sight p10 / p50 / p90 m |"
     << " needed p50 m | blocked: oncoming / own lane |\n|";
  for (std::size_t i = 0; i < aggregate.labels.size() + 10; ++i) md << "---|";
  md << "\n";
  for (const SeedGroup& g : aggregate.groups) {
    const double n = MeanOf(g, "pass_decisions");
    if (!(n > 0)) continue;
    md << "|";
    for (const Assignment& a : g.values) md << " " << DisplayText(a.value) << " |";
    md << " " << Text("%.0f", n) << " |";
    for (const char* outcome :
         {"pass_yield", "pass_infeasible", "pass_unsolved", "pass_not_chosen", "pass_no_exit", "pass_applied"})
      md << " " << Text("%.1f %%", 100 * MeanOf(g, outcome) / n) << " |";
    md << " " << Text("%.0f", MeanOf(g, "sight_p10_m")) << " / " << Text("%.0f", MeanOf(g, "sight_p50_m")) << " / "
       << Text("%.0f", MeanOf(g, "sight_p90_m")) << " | " << Text("%.0f", MeanOf(g, "sight_needed_p50_m")) << " | ";
    const double measured = MeanOf(g, "sight_needed_count") + MeanOf(g, "sight_needed_blocked");
    auto share = [&](const char* metric) { return measured > 0 ? 100 * MeanOf(g, metric) / measured : std::nan(""); };
    md << Text("%.0f %%", share("sight_needed_blocked_oncoming")) << " / " << Text("%.0f %%", share("sight_needed_blocked_own_lane"))
       << " |\n";
  }
  return md.str() + "\n";
}

}  // namespace overtake::experiments
