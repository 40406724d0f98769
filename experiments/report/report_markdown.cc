#include "experiments/report/report_markdown.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "experiments/report/report_claims.h"
#include "experiments/report/run_metrics.h"
#include "experiments/report/why_no_pass.h"
#include "experiments/sweep/toml_text.h"

namespace overtake::experiments {
namespace {

// The table's metric columns: name in MetricColumns(), header, printf format.
struct TableColumn {
  const char* metric;
  const char* header;
  const char* format;
};
constexpr TableColumn kTable[] = {
    {"success_ratio", "success ratio", "%.2f"},     {"attempts_per_cav", "attempts/CAV", "%.2f"},
    {"successes_per_cav", "successes/CAV", "%.2f"}, {"cav_collisions", "CAV collisions", "%.1f"},
    {"collisions_total", "collisions", "%.1f"},     {"min_gap_oncoming_m", "min oncoming gap m", "%.1f"},
    {"time_in_oncoming_s", "time oncoming s", "%.0f"}, {"mean_speed_cav", "CAV m/s", "%.2f"},
    {"mean_speed_hdv", "HDV m/s", "%.2f"},          {"throughput_per_hour", "veh/h", "%.0f"},
    {"fallbacks", "fallbacks", "%.1f"},             {"solve_mean_ms", "solve mean ms", "%.2f"},
    {"solve_p50_ms", "solve p50 ms", "%.3f"},       {"solve_p99_ms", "solve p99 ms", "%.1f"},
    {"solve_max_ms", "solve max ms", "%.1f"},
};

std::string Format(const char* format, double x) {
  if (std::isnan(x)) return "–";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

// "mean" for one value, "mean [lo, hi]" (ShownBand) for several.
std::string Cell(const SeedStatistics& s, const char* format) {
  if (s.n == 0) return "–";
  std::string cell = Format(format, s.mean);
  const Band band = ShownBand(s);
  if (s.n > 1 || s.kind == IntervalKind::kWilson) cell += " [" + Format(format, band.lo) + ", " + Format(format, band.hi) + "]";
  return cell;
}

}  // namespace

std::string RepoRelative(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path absolute = fs::weakly_canonical(fs::absolute(path), ec);
  if (ec) return path.string();
  for (fs::path dir = absolute.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / ".git", ec)) return fs::relative(absolute, dir, ec).string();
    if (dir == dir.root_path()) break;
  }
  return path.string();
}

std::string SweepReportMarkdown(const SweepManifest& manifest, const SeedAggregate& aggregate,
                                const std::vector<Figure>& figures, const std::vector<std::string>& problems,
                                double control_period_ms, const std::string& solve_time_section) {
  std::ostringstream md;
  md << "# Sweep report\n\n"
     << "- sweep file: `" << RepoRelative(manifest.spec.source) << "`\n"
     << "- base config: `" << RepoRelative(manifest.spec.base) << "`\n";
  for (const GridAxis& axis : manifest.spec.grid) {
    md << "- grid `" << axis.key << "`:";
    for (const std::string& v : axis.values) md << " " << DisplayText(v);
    md << "\n";
  }
  for (const Assignment& a : manifest.spec.fixed) md << "- set `" << a.key << " = " << a.value << "`\n";
  md << "- points: " << manifest.points.size() << "; per-point values in `../summary.csv`, over seeds in "
     << "`aggregate.csv`\n\n"
     << "Cells are the mean over seeds; with several seeds, brackets give the 95% t-interval "
     << "x̄ ± t(0.975, n-1) s/√n (exact Student quantiles, clipped at 0) when n >= " << kMinSeedsForInterval
     << ", else the min-max range (aggregate.csv has both). The success ratio is pooled over seeds "
     << "(all successes / all attempts) with its 95% Wilson interval, also for one seed. Collisions and "
     << "fallbacks are per run.\n\n|";
  for (const std::string& label : aggregate.labels) md << " " << label << " |";
  md << " runs |";
  for (const TableColumn& c : kTable) md << " " << c.header << " |";
  md << "\n|";
  for (std::size_t i = 0; i < aggregate.labels.size() + 1 + std::size(kTable); ++i) md << "---|";
  md << "\n";
  for (const SeedGroup& g : aggregate.groups) {
    md << "|";
    for (const Assignment& a : g.values) md << " " << DisplayText(a.value) << " |";
    md << " " << g.runs << " |";
    for (const TableColumn& c : kTable) md << " " << Cell(g.metrics[MetricIndex(c.metric)], c.format) << " |";
    md << "\n";
  }
  md << "\n" << WhyNoPassMarkdown(aggregate);
  md << "\n" << ClaimsMarkdown(aggregate, control_period_ms) << "\n" << solve_time_section;
  md << "\n## Figures\n\nEach figure is a PNG with an SVG beside it, and its gnuplot script and data (NAME.gp, NAME.dat).\n\n";
  for (const Figure& f : figures) md << "- " << f.caption << "\n\n  ![" << f.caption << "](" << f.file << ")\n\n";
  if (!problems.empty()) {
    md << "## Missing\n\n";
    for (const std::string& p : problems) md << "- " << p << "\n";
  }
  return md.str();
}

}  // namespace overtake::experiments
