#include "experiments/report/sweep_report.h"

#include <algorithm>
#include <exception>

#include "config/config.h"
#include "experiments/report/report_markdown.h"
#include "experiments/report/seed_aggregation.h"
#include "experiments/report/solve_distribution.h"
#include "experiments/report/sweep_figures.h"
#include "experiments/report/sweep_table.h"
#include "experiments/sweep/sweep_manifest.h"
#include "io/atomic_file.h"
#include "io/number_text.h"
#include "io/output_folder.h"

namespace overtake::experiments {
namespace {

namespace fs = std::filesystem;

bool InGrid(const SweepManifest& m, const std::string& key) {
  return std::any_of(m.spec.grid.begin(), m.spec.grid.end(), [&](const GridAxis& a) { return a.key == key; });
}

// The second title line of the figures: the fixed values that matter for reading them
// (flow, penetration when not swept; simulated and measured time), from a run's resolved
// config.toml; and the control period for the solve-time budget line.
FigureSettings FigureSettingsFromRun(const SweepManifest& m, const fs::path& run_folder) {
  FigureSettings settings;
  try {
    config::Config c = config::Config::FromFile(run_folder / "config.toml");
    std::string context;
    if (!InGrid(m, "traffic.flow")) context += "flow " + io::NumberText(c.Number("traffic.flow", 6)) + " veh/min, ";
    if (!InGrid(m, "traffic.penetration")) {
      context += "penetration " + io::NumberText(c.Number("traffic.penetration", 0.25)) + ", ";
    }
    const double duration = c.Number("sim.duration", 3600), warmup = c.Number("sim.warmup", 300);
    context += io::NumberText(duration) + " s per run (" + io::NumberText(std::max(0.0, duration - warmup)) +
               " s measured)";
    settings.context = context;
    settings.control_period_ms = 1000.0 * c.Number("control.period", 0.5);
  } catch (const std::exception&) {
    // No readable config: figures without the context line.
  }
  return settings;
}

bool EndsWith(const std::string& name, const std::string& tail) {
  return name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
}

// What DIR/report/ may hold: what a report writes there (its tables, figures with their
// scripts and data, gnuplot logs); an earlier report's files are replaced.
io::EntryKind ClassifyReportEntry(const std::string& name) {
  for (const char* tail : {".png", ".svg", ".gp", ".dat", ".gp.log"})
    if (EndsWith(name, tail)) return io::EntryKind::kOwned;
  return name == "report.md" || name == "aggregate.csv" ? io::EntryKind::kOwned : io::EntryKind::kForeign;
}

}  // namespace

int WriteSweepSummary(const fs::path& sweep_dir) {
  const SweepManifest manifest = ReadSweepManifest(sweep_dir / "sweep.json");
  const SweepTable table = ReadSweepTable(sweep_dir, manifest);
  WriteSummaryCsv(sweep_dir / "summary.csv", table);
  return static_cast<int>(table.rows.size());
}

SweepReportSummary WriteSweepReport(const fs::path& sweep_dir) {
  const SweepManifest manifest = ReadSweepManifest(sweep_dir / "sweep.json");
  const fs::path report_dir = sweep_dir / "report";
  io::CheckOutputFolder(report_dir, ClassifyReportEntry, "overtake report");
  const SweepTable table = ReadSweepTable(sweep_dir, manifest);
  WriteSummaryCsv(sweep_dir / "summary.csv", table);
  const SeedAggregate aggregate = AggregateOverSeeds(table);
  io::ClearOwnedEntries(report_dir, ClassifyReportEntry);
  fs::create_directories(report_dir);
  WriteAggregateCsv(report_dir / "aggregate.csv", aggregate);

  SweepReportSummary summary;
  summary.points = static_cast<int>(manifest.points.size());
  summary.rows = static_cast<int>(table.rows.size());
  summary.problems = table.missing;
  const FigureSettings settings =
      table.rows.empty() ? FigureSettings{} : FigureSettingsFromRun(manifest, sweep_dir / "runs" / table.rows[0].point.id);
  std::vector<Figure> figures = DrawSweepFigures(report_dir, aggregate, settings, &summary.problems);
  const std::vector<SolveQuantiles> quantiles =
      DrawSolveDistribution(sweep_dir, report_dir, table, settings, &figures, &summary.problems);
  for (const Figure& f : figures) summary.figures.push_back((report_dir / f.file).string());
  summary.report_md = report_dir / "report.md";
  io::AtomicWriteFile(summary.report_md, SweepReportMarkdown(manifest, aggregate, figures, summary.problems, settings.control_period_ms,
                                                               SolveDistributionMarkdown(quantiles, settings.control_period_ms)));
  return summary;
}

}  // namespace overtake::experiments
