#include "experiments/report/solve_distribution.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "experiments/report/gnuplot.h"
#include "experiments/report/paper_reference.h"
#include "experiments/report/seed_aggregation.h"
#include "experiments/sweep/grid.h"
#include "io/atomic_file.h"
#include "io/number_text.h"

namespace overtake::experiments {
namespace {

namespace fs = std::filesystem;

// The solve times of one run: the `period_ms` column of solves.csv, else `ms`.
std::vector<double> ReadSolveTimes(const fs::path& csv) {
  std::vector<double> out;
  std::ifstream in(csv);
  std::string line;
  if (!std::getline(in, line)) return out;
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  auto column = std::find(header.begin(), header.end(), "period_ms");
  if (column == header.end()) column = std::find(header.begin(), header.end(), "ms");
  if (column == header.end()) return out;
  const std::size_t index = static_cast<std::size_t>(column - header.begin());
  while (std::getline(in, line)) {
    std::size_t start = 0;
    for (std::size_t k = 0; k < index && start != std::string::npos; ++k) {
      start = line.find(',', start);
      if (start != std::string::npos) ++start;
    }
    if (start == std::string::npos) continue;
    const double x = std::strtod(line.c_str() + start, nullptr);
    if (std::isfinite(x)) out.push_back(x);
  }
  return out;
}

// The series of a row: its grid values but the seed and the x axis (SeriesTitle); `labels`:
// AxisLabels of the grid without the seed axis.
std::string SeriesOf(const SweepRow& row, const std::vector<std::string>& labels) {
  std::vector<Assignment> values;
  for (const Assignment& a : row.point.values)
    if (a.key != kSeedKey) values.push_back(a);
  std::size_t x = values.size();
  for (std::size_t k = 0; k < values.size(); ++k)
    if (values[k].key == "traffic.flow" || values[k].key == "traffic.penetration") x = k;
  const std::string title = SeriesTitle(values, x, labels);
  return title.empty() ? "all runs" : title;
}

std::string Num(double v) { return std::isnan(v) ? "NaN" : io::NumberText(v); }

}  // namespace

double NearestRank(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = sorted.size();
  const std::size_t rank = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(q * static_cast<double>(n))));
  return sorted[std::min(rank, n) - 1];
}

std::vector<SolveQuantiles> DrawSolveDistribution(const fs::path& sweep_dir, const fs::path& report_dir,
                                                  const SweepTable& table, const FigureSettings& settings,
                                                  std::vector<Figure>* figures, std::vector<std::string>* problems) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> times;
  std::vector<GridAxis> axes;
  for (const GridAxis& a : table.grid)
    if (a.key != kSeedKey) axes.push_back(a);
  const std::vector<std::string> labels = AxisLabels(axes);
  for (const SweepRow& row : table.rows) {
    std::vector<double> t = ReadSolveTimes(sweep_dir / "runs" / row.point.id / "solves.csv");
    if (t.empty()) continue;
    const std::string series = SeriesOf(row, labels);
    if (!times.count(series)) order.push_back(series);
    std::vector<double>& all = times[series];
    all.insert(all.end(), t.begin(), t.end());
  }
  std::vector<SolveQuantiles> out;
  if (order.empty()) return out;
  const double budget = settings.control_period_ms;
  std::ostringstream data;
  double lowest = budget;
  for (const std::string& series : order) {
    std::vector<double>& t = times[series];
    std::sort(t.begin(), t.end());
    SolveQuantiles q{series, t.size(), NearestRank(t, 0.5), NearestRank(t, 0.9), NearestRank(t, 0.99),
                     NearestRank(t, 0.999), t.back(), 0.0};
    q.over_budget = static_cast<double>(t.end() - std::upper_bound(t.begin(), t.end(), budget)) / t.size();
    out.push_back(q);
    lowest = std::min(lowest, std::max(1e-4, t.front()));
    // The CDF at 400 evenly spaced levels, and finer in the tail (every 1e-4 above 0.99).
    data << "# " << series << ": solve time (ms), F\n";
    for (int k = 0; k <= 400; ++k) data << Num(NearestRank(t, k / 400.0)) << " " << Num(k / 400.0) << "\n";
    for (int k = 1; k <= 100; ++k) {
      const double level = 0.99 + k * 1e-4;
      data << Num(NearestRank(t, level)) << " " << Num(level) << "\n";
    }
    data << "\n\n";
  }
  const std::string name = "solve_time_distribution";
  io::AtomicWriteFile(report_dir / (name + ".dat"), data.str());
  std::ostringstream gp;
  gp << "cd " << GnuplotString(report_dir.string()) << "\n"
     << "set title " << GnuplotString("Closed-loop solve time per decision (all solves of a period), CDF\n" +
                                      settings.context)
     << "\n"
     << "set xlabel \"solve time per decision (ms, log scale)\"\nset ylabel \"share of decisions\"\n"
     << "set logscale x\nset format x \"%g\"\nset yrange [0:1.02]\n"
     << "set xrange [" << Num(lowest / 2) << ":" << Num(budget * 3) << "]\n"
     << "set arrow from first " << Num(budget) << ", graph 0 to first " << Num(budget)
     << ", graph 1 nohead lw 2 dt 3 lc rgb \"black\"\n"
     << "set label " << GnuplotString("control period " + Num(budget) + " ms") << " at first " << Num(budget * 0.9)
     << ", graph 0.5 right\n"
     << "set arrow from first " << Num(kPaperMeanSolveMs) << ", graph 0 to first " << Num(kPaperMeanSolveMs)
     << ", graph 1 nohead lw 1 dt 4 lc rgb \"gray40\"\n"
     << "set label " << GnuplotString("paper's mean " + Num(kPaperMeanSolveMs) + " ms") << " at first "
     << Num(kPaperMeanSolveMs * 0.9) << ", graph 0.3 right tc rgb \"gray40\"\n"
     << "plot ";
  for (std::size_t i = 0; i < order.size(); ++i)
    gp << (i ? ", \\\n     " : "") << GnuplotString(name + ".dat") << " index " << i << " using 1:2 with lines lw 2 title "
       << GnuplotString(order[i]);
  gp << "\n";
  std::string why;
  const std::string script = GnuplotHeader(report_dir / (name + ".png")) + gp.str() +
                             GnuplotSvgCopy(report_dir / (name + ".svg"));
  if (RunGnuplot(report_dir / (name + ".gp"), script, &why)) {
    figures->push_back({name + ".png", "Closed-loop solve time per decision (CDF per series) against the " +
                                           Num(budget) + " ms control period and the paper's " +
                                           Num(kPaperMeanSolveMs) + " ms mean"});
  } else {
    problems->push_back(name + ".png: " + why);
  }
  return out;
}

std::string SolveDistributionMarkdown(const std::vector<SolveQuantiles>& quantiles, double control_period_ms) {
  if (quantiles.empty()) return "";
  std::ostringstream md;
  md << "## Solve time per decision\n\nEvery solve of one decision together (the safe profile solves two or three "
        "problems), pooled over the series' runs; nearest-rank quantiles, ms.\n\n"
     << "| series | decisions | p50 | p90 | p99 | p99.9 | max | over " << io::NumberText(control_period_ms)
     << " ms |\n|---|---|---|---|---|---|---|---|\n";
  for (const SolveQuantiles& q : quantiles) {
    char row[256];
    std::snprintf(row, sizeof row, "| %s | %zu | %.3f | %.3f | %.3f | %.3f | %.1f | %.4f %% |\n", q.series.c_str(),
                  q.decisions, q.p50, q.p90, q.p99, q.p999, q.max, 100 * q.over_budget);
    md << row;
  }
  return md.str() + "\n";
}

}  // namespace overtake::experiments
