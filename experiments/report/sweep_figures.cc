#include "experiments/report/sweep_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "experiments/report/gnuplot.h"
#include "experiments/report/paper_reference.h"
#include "experiments/report/run_metrics.h"
#include "experiments/sweep/toml_text.h"
#include "io/atomic_file.h"
#include "io/number_text.h"

namespace overtake::experiments {
namespace {

namespace fs = std::filesystem;

// An x axis of the paper's figures.
struct XAxis {
  const char* key;
  const char* name;   // in file names
  const char* title;  // in figure titles
  const char* label;  // axis label, with the unit
};
constexpr XAxis kXAxes[] = {
    {"traffic.flow", "flow", "flow rate", "flow rate (vehicles/min entering per direction)"},
    {"traffic.penetration", "penetration", "CAV penetration", "CAV penetration (share of inserted vehicles)"},
};

// A metric plotted over an x axis, with an optional companion metric drawn dashed in each
// series' colour where any group has it.
struct LineMetric {
  const char* column;
  const char* title;  // first title line, "... over <x>" appended
  bool unit_range;    // y in [0, 1]
  const char* companion = nullptr;       // metric column
  const char* companion_name = nullptr;  // appended to the series title
};
constexpr LineMetric kLineMetrics[] = {
    {"success_ratio", "Overtake success ratio", true},
    {"attempts_per_cav", "Overtakes attempted per CAV", false},
    {"successes_per_cav", "Successful overtakes per CAV", false},
    {"sight_p50_m", "Sight distance behind a slower leader (median, m; dashed: the sight the pass needs)", false,
     "sight_needed_p50_m", "needed"},
};

// Keys whose values name a series on their own: the information mode (the paper's names)
// and plan sharing ("+ plans", nothing when off), so that a mode x share_plans grid reads
// "cooperative (V2V) + plans".
bool NamesItself(const std::string& key) { return key == "cav.mode" || key == "v2v.share_plans"; }

std::string SeriesValueName(const std::string& key, const std::string& value) {
  if (key == "cav.mode") {
    if (value == "single") return "single agent (own sensors)";
    if (value == "cooperative") return "cooperative (V2V)";
    if (value == "global") return "global info";
  }
  if (key == "v2v.share_plans") return value == "true" ? "+ plans" : "";
  return value;
}

}  // namespace

std::string SeriesTitle(const std::vector<Assignment>& values, std::size_t x, const std::vector<std::string>& labels) {
  bool self_named = true;
  for (std::size_t k = 0; k < values.size(); ++k)
    if (k != x) self_named = self_named && NamesItself(values[k].key);
  std::string title;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k == x) continue;
    const std::string shown = SeriesValueName(values[k].key, DisplayText(values[k].value));
    if (self_named) {
      if (!shown.empty()) title += (title.empty() ? "" : " ") + shown;
    } else {
      title += (title.empty() ? "" : ", ") + (values.size() == 2 ? shown : labels[k] + "=" + shown);
    }
  }
  return title;
}

namespace {

// One line of a figure: the groups sharing every grid value but the x axis, by x.
struct Series {
  std::string title;
  std::vector<std::pair<double, const SeedGroup*>> points;
};

// Groups split into series over axis `x` (its numeric value); the title is the series'
// other values ("single agent (own sensors)", or "mode=single, seed=..." for several).
std::vector<Series> SplitSeries(const SeedAggregate& aggregate, std::size_t x) {
  std::map<std::vector<std::string>, std::size_t> index;
  std::vector<Series> series;
  for (const SeedGroup& g : aggregate.groups) {
    std::vector<std::string> others;
    for (std::size_t k = 0; k < g.values.size(); ++k)
      if (k != x) others.push_back(g.values[k].value);
    const std::string title = SeriesTitle(g.values, x, aggregate.labels);
    auto [it, inserted] = index.emplace(others, series.size());
    if (inserted) series.push_back({title.empty() ? "all runs" : title, {}});
    series[it->second].points.emplace_back(std::strtod(g.values[x].value.c_str(), nullptr), &g);
  }
  for (Series& s : series) {
    std::sort(s.points.begin(), s.points.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
  }
  return series;
}

// A number in gnuplot data and scripts (gnuplot reads NaN as a missing point).
std::string Num(double v) { return std::isnan(v) ? "NaN" : io::NumberText(v); }

int MaxRuns(const SeedAggregate& aggregate) {
  int runs = 0;
  for (const SeedGroup& g : aggregate.groups) runs = std::max(runs, g.runs);
  return runs;
}

// "mean of 3 seeds, bars: <BandName>" for the figure of `metric` (success_ratio: pooled).
std::string SeedNote(const SeedAggregate& aggregate, bool bars, std::size_t metric) {
  const int runs = MaxRuns(aggregate);
  const bool pooled = aggregate.groups.front().metrics[metric].kind == IntervalKind::kWilson;
  if (runs <= 1 && !pooled) return "one seed per point";
  const std::string what = pooled ? "pooled over " + std::to_string(runs) + (runs == 1 ? " seed" : " seeds")
                                  : "mean of " + std::to_string(runs) + " seeds";
  if (!bars) return what;
  return what + ", bars: " + (pooled ? BandName(aggregate.groups.front().metrics[metric]) : BandName(runs));
}

std::string SecondLine(const FigureSettings& settings, const SeedAggregate& aggregate, bool bars, std::size_t metric) {
  return (settings.context.empty() ? "" : settings.context + "; ") + SeedNote(aggregate, bars, metric);
}

// Series i of n is drawn shifted by (i - (n-1)/2) * 1% of the x span, so that the bars of
// series at the same x do not hide each other.
double Dodge(std::size_t i, std::size_t n, const std::vector<Series>& series) {
  double lo = 0, hi = 0;
  bool first = true;
  for (const Series& s : series) {
    for (const auto& p : s.points) {
      lo = first ? p.first : std::min(lo, p.first);
      hi = first ? p.first : std::max(hi, p.first);
      first = false;
    }
  }
  return (static_cast<double>(i) - (static_cast<double>(n) - 1) / 2) * 0.01 * (hi - lo);
}

// Blocks of "x mean band_lo band_hi" (x dodged), one per series (gnuplot `index`).
std::string LineData(const std::vector<Series>& series, std::size_t metric) {
  std::ostringstream d;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    d << "# " << s.title << ": x (shifted by " << Num(Dodge(i, series.size(), series)) << ") mean band_lo band_hi\n";
    for (const auto& [x, g] : s.points) {
      const SeedStatistics& st = g->metrics[metric];
      const Band band = ShownBand(st);
      d << Num(x + Dodge(i, series.size(), series)) << " " << Num(st.mean) << " " << Num(band.lo) << " "
        << Num(band.hi) << "\n";
    }
    d << "\n\n";
  }
  return d.str();
}

bool SeriesHas(const Series& series, std::size_t metric) {
  for (const auto& point : series.points)
    if (!std::isnan(point.second->metrics[metric].mean)) return true;
  return false;
}

bool Draw(const fs::path& dir, const std::string& name, const std::string& data, const std::string& body,
          std::vector<std::string>* problems) {
  io::AtomicWriteFile(dir / (name + ".dat"), data);
  std::string why;
  const std::string script = GnuplotHeader(dir / (name + ".png")) + body + GnuplotSvgCopy(dir / (name + ".svg"));
  if (RunGnuplot(dir / (name + ".gp"), script, &why)) return true;
  problems->push_back(name + ".png: " + why);
  return false;
}

void DrawLineFigures(const fs::path& dir, const SeedAggregate& aggregate, const FigureSettings& settings,
                     std::vector<Figure>& figures, std::vector<std::string>* problems) {
  for (const XAxis& axis : kXAxes) {
    std::size_t x = aggregate.axes.size();
    for (std::size_t k = 0; k < aggregate.axes.size(); ++k) {
      if (aggregate.axes[k].key == axis.key && aggregate.axes[k].values.size() >= 2) x = k;
    }
    if (x == aggregate.axes.size()) continue;
    const std::vector<Series> series = SplitSeries(aggregate, x);
    for (const LineMetric& metric : kLineMetrics) {
      const std::string name = std::string(metric.column) + "_over_" + axis.name;
      const std::string title = std::string(metric.title) + " over " + axis.title;
      std::ostringstream gp;
      const std::size_t column = MetricIndex(metric.column);
      gp << "set title " << GnuplotString(title + "\n" + SecondLine(settings, aggregate, true, column)) << "\n"
         << "set xlabel " << GnuplotString(axis.label) << "\n"
         << "set ylabel " << GnuplotString(MetricColumns()[MetricIndex(metric.column)].label) << "\n"
         << "set offsets graph 0.03, graph 0.03, 0, 0\n"
         << (metric.unit_range ? "set yrange [0:1.05]\n" : "set yrange [0:*]\n") << "plot ";
      for (std::size_t i = 0; i < series.size(); ++i) {
        gp << (i ? ", \\\n     " : "") << GnuplotString(name + ".dat") << " index " << i
           << " using 1:2:3:4 with yerrorlines lw 2 pt " << (5 + 2 * i) << " ps 1.3 lc " << (i + 1) << " title "
           << GnuplotString(series[i].title);
      }
      std::string data = LineData(series, column);
      if (metric.companion) {
        const std::size_t companion = MetricIndex(metric.companion);
        data += LineData(series, companion);
        for (std::size_t i = 0; i < series.size(); ++i) {
          if (!SeriesHas(series[i], companion)) continue;
          gp << ", \\\n     " << GnuplotString(name + ".dat") << " index " << (series.size() + i)
             << " using 1:2 with linespoints lw 2 dt 2 pt " << (4 + 2 * i) << " ps 1.1 lc " << (i + 1) << " title "
             << GnuplotString(series[i].title + " " + metric.companion_name);
        }
      }
      gp << "\n";
      const std::string script = "cd " + GnuplotString(dir.string()) + "\n" + gp.str();
      if (Draw(dir, name, data, script, problems)) {
        figures.push_back({name + ".png", title + " (" + SeedNote(aggregate, true, column) + ")"});
      }
    }
  }
}

// Solve-time p50 and p99 (means over seeds) per point: over the first x axis that varies,
// one colour per series; else over the point index with the points' values as tick labels.
void DrawSolveTimeFigure(const fs::path& dir, const SeedAggregate& aggregate, const FigureSettings& settings,
                         std::vector<Figure>& figures, std::vector<std::string>* problems) {
  const std::size_t p50 = MetricIndex("solve_p50_ms"), p99 = MetricIndex("solve_p99_ms");
  std::size_t x = aggregate.axes.size();
  const XAxis* axis = nullptr;
  for (const XAxis& a : kXAxes) {
    for (std::size_t k = 0; k < aggregate.axes.size() && axis == nullptr; ++k) {
      if (aggregate.axes[k].key == a.key && aggregate.axes[k].values.size() >= 2) x = k, axis = &a;
    }
  }
  std::vector<Series> series;
  std::ostringstream xtics;
  if (axis != nullptr) {
    series = SplitSeries(aggregate, x);
  } else {
    Series all{"", {}};
    xtics << "set xtics rotate by -30 (";
    for (std::size_t i = 0; i < aggregate.groups.size(); ++i) {
      std::string label;
      // Two appends, not `"," + text`: GCC 12 warns (-Wrestrict, a false positive) on operator+
      // of a literal and a temporary string here.
      for (const Assignment& a : aggregate.groups[i].values) {
        if (!label.empty()) label += ',';
        label += DisplayText(a.value);
      }
      all.points.emplace_back(static_cast<double>(i), &aggregate.groups[i]);
      xtics << (i ? ", " : "") << GnuplotString(label.empty() ? "run" : label) << " " << i;
    }
    xtics << ")\n";
    series.push_back(all);
  }
  std::ostringstream data;
  double lowest = settings.control_period_ms;
  for (const Series& s : series) {
    data << "# " << s.title << ": x p50 p99\n";
    for (const auto& [xv, g] : s.points) {
      data << Num(xv) << " " << Num(g->metrics[p50].mean) << " " << Num(g->metrics[p99].mean) << "\n";
      if (g->metrics[p50].mean > 0) lowest = std::min(lowest, g->metrics[p50].mean);
    }
    data << "\n\n";
  }
  const std::string name = "solve_time";
  const double budget = settings.control_period_ms;
  std::ostringstream gp;
  gp << "cd " << GnuplotString(dir.string()) << "\n"
     << "set title " << GnuplotString("MPC solve time per point (p50 solid, p99 dashed)\n" + SecondLine(settings, aggregate, false, p50))
     << "\n"
     << "set xlabel " << GnuplotString(axis != nullptr ? axis->label : "grid point") << "\n"
     << "set ylabel \"solve time per MPC step (ms, log scale)\"\n"
     << "set logscale y\nset format y \"%g\"\n"
     << "set yrange [" << Num(lowest / 3) << ":" << Num(settings.control_period_ms * 3) << "]\n"
     << "set offsets graph 0.03, graph 0.03, 0, 0\n"
     << "set arrow from graph 0, first " << Num(budget) << " to graph 1, first " << Num(budget)
     << " nohead lw 2 dt 3 lc rgb \"black\"\n"
     << "set label " << GnuplotString("control period Ts = " + Num(budget) + " ms (the solve budget)")
     << " at graph 0.02, first " << Num(budget * 1.3) << "\n"
     << "set arrow from graph 0, first " << Num(kPaperMeanSolveMs) << " to graph 1, first " << Num(kPaperMeanSolveMs)
     << " nohead lw 1 dt 4 lc rgb \"gray40\"\n"
     << "set label " << GnuplotString("the paper's mean solve time, " + Num(kPaperMeanSolveMs) + " ms")
     << " at graph 0.02, first " << Num(kPaperMeanSolveMs * 1.3) << " tc rgb \"gray40\"\n"
     << xtics.str() << "plot ";
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string t = series[i].title.empty() ? "" : series[i].title + " ";
    gp << (i ? ", \\\n     " : "") << GnuplotString(name + ".dat") << " index " << i
       << " using 1:2 with linespoints lw 2 pt 7 lc " << (i + 1) << " title " << GnuplotString(t + "p50") << ", \\\n     "
       << GnuplotString(name + ".dat") << " index " << i << " using 1:3 with linespoints lw 2 dt 2 pt 9 lc " << (i + 1)
       << " title " << GnuplotString(t + "p99");
  }
  gp << "\n";
  if (Draw(dir, name, data.str(), gp.str(), problems)) {
    figures.push_back({name + ".png", "Solve time p50 / p99 per point against the " +
                                          Num(settings.control_period_ms) + " ms control period and the paper's " +
                                          Num(kPaperMeanSolveMs) + " ms mean"});
  }
}

}  // namespace

std::vector<Figure> DrawSweepFigures(const fs::path& report_dir, const SeedAggregate& aggregate,
                                     const FigureSettings& settings, std::vector<std::string>* problems) {
  std::vector<Figure> figures;
  if (aggregate.groups.empty()) return figures;
  DrawLineFigures(report_dir, aggregate, settings, figures, problems);
  DrawSolveTimeFigure(report_dir, aggregate, settings, figures, problems);
  return figures;
}

}  // namespace overtake::experiments
