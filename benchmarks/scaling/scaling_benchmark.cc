// Scaling of every backend's solve time (issue 13, item 4) along three axes of seeded random
// scenes (tests/support/scaling_scenes.h):
//   horizon_fixed_seconds  H in {10, 20, 40, 80, 160}, Ts = 10 s / H   (n = 4 vehicles)
//   horizon_fixed_step     H in {10, 20, 40, 80, 160}, Ts = 0.5 s      (n = 4 vehicles)
//   vehicles               n in {0, 1, 2, 4, 7, 10, 14}, H = 20, Ts = 0.5 s
// with the same --scenes seeds 0..S-1 at every point of an axis.
//
// Google Benchmark times the solves of one scene (BM_Scaling/<axis>/<backend>/<point>/<seed>):
// with --benchmark_min_time=t a scene is solved until t seconds of solving, at least once, so
// that a slow solve runs once. Every solve has the wall-time limit --time_limit_ms (default
// 2000 ms, the backend's time_limit_ms setting). After the run, per axis, backend and point:
// median, p90, p99 and max over scenes of the per-scene median solve time, median nodes and QPs,
// median time per QP, the count of every status, and `limit`: scenes whose solve was stopped by
// a limit (status time_limit, a search "stopped by" a limit, or a solve time at the limit),
// which never count as solved. A point where at least half of the scenes hit the limit is
// "limited": its median is only a lower bound and it is left out of the fits. To bound the
// run time, a point stops once half of its scenes have hit the limit (it is limited whatever
// the others do), and after a limited point the larger points of that axis run on the first
// --scenes_after_limit scenes only (default 2; 0: all): they report what the backend reaches
// there without spending the limit on every scene (nlopt-round overruns it: one SLSQP
// iteration at H = 160 takes seconds).
//
// Growth exponents: the least-squares slope of log(median time) against log(H) (horizon
// axes) or log(n + 1) (vehicle axis) over the points that are not limited, and the same for
// the median nodes and the median time per QP, so that the growth splits into more nodes and
// dearer QPs. Written to --out (default out/bench/scaling): <axis>.csv, <axis>.json (points
// and fits), <axis>_scenes.csv (one row per backend, point and scene) and exponents.csv.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "benchmarks/common/bench_support.h"
#include "formulation/instance.h"
#include "io/atomic_file.h"
#include "io/csv.h"
#include "io/number_text.h"
#include "solvers/registry.h"
#include "tests/support/scaling_scenes.h"

namespace {

namespace fs = std::filesystem;
namespace ts = overtake::test_support;
using overtake::bench::Percentile;
using overtake::formulation::Instance;
using overtake::solvers::Status;

constexpr double kControlBudgetMs = 500.0;

const Status kStatuses[] = {Status::kOptimal,    Status::kFeasible,  Status::kInfeasible,
                            Status::kNoSolution, Status::kTimeLimit, Status::kError};

struct Flags {
  std::vector<ts::ScalingAxis> axes = ts::AllScalingAxes();
  std::vector<std::string> backends{"bnb", "enum", "ipopt-round", "nlopt-round"};
  int scenes = 10;                // seeds 0..scenes-1 at every point
  double time_limit_ms = 2000.0;  // wall-time limit of every solve, ms
  int scenes_after_limit = 2;     // after a limited point, the axis's larger points run on this
                                  // many scenes only (0: on all)
  fs::path out = "out/bench/scaling";
  ts::ScalingSceneOptions scene;  // T, Ts, H of the vehicle axis, n of the horizon axes
};

// The solves of one scene by one backend.
struct SceneResult {
  std::vector<double> ms;  // solve_time_ms of every solve
  std::int64_t nodes = 0;
  std::int64_t qps = 0;
  Status status = Status::kError;
  bool limited = false;  // some solve was stopped by a limit
};

struct Point {
  int value = 0;  // H or n
  std::vector<Instance> scenes;
  std::map<std::string, std::vector<SceneResult>> results;  // by backend, one per scene
};

struct Axis {
  ts::ScalingAxis axis;
  std::vector<Point> points;
};

// One point's summary for one backend.
struct PointSummary {
  int value = 0, horizon = 0, vehicles = 0;
  double dt = 0.0;
  std::size_t scenes = 0;
  double median_ms = 0, p90_ms = 0, p99_ms = 0, max_ms = 0;
  double nodes = 0, qps = 0, ms_per_qp = 0;  // medians over scenes
  std::map<Status, int> statuses;
  int limit = 0;   // scenes stopped by a limit
  int solved = 0;  // a plan or a proof of infeasibility, not stopped by a limit
  bool limited() const { return scenes > 0 && 2 * limit >= static_cast<int>(scenes); }
};

// A least-squares line log y = a + slope log x over the points that were not limited.
struct Fit {
  std::optional<double> slope;
  int points = 0;
};

bool StoppedByLimit(const overtake::solvers::Solution& s, double limit_ms) {
  return s.status == Status::kTimeLimit || s.message.find("stopped by") != std::string::npos ||
         s.message.find("time limit") != std::string::npos || s.solve_time_ms >= 0.98 * limit_ms;
}

PointSummary Summarize(const Point& point, const std::vector<SceneResult>& results);

// Whether the point before `index` of `axis` was limited for `backend` (then, past the first
// --scenes_after_limit scenes, the point is not run: its time is known to be at the limit).
bool AfterLimitedPoint(const Axis& axis, std::size_t index, const std::string& backend) {
  if (index == 0) return false;
  const Point& before = axis.points[index - 1];
  return Summarize(before, before.results.at(backend)).limited();
}

void SolveScene(benchmark::State& state, const Flags* flags, const std::string& backend_name, Axis* axis,
                std::size_t index, int scene) {
  Point* point = &axis->points[index];
  if (flags->scenes_after_limit > 0 && scene >= flags->scenes_after_limit &&
      AfterLimitedPoint(*axis, index, backend_name)) {
    state.SkipWithError("not run: the axis's previous point was limited (--scenes_after_limit)");
    return;
  }
  const auto& done = point->results[backend_name];
  const auto hits = std::count_if(done.begin(), done.end(), [](const SceneResult& r) { return r.limited; });
  if (2 * hits >= static_cast<std::ptrdiff_t>(done.size())) {
    state.SkipWithError("not run: half of this point's scenes hit the limit already");
    return;
  }
  auto backend = overtake::solvers::Create(backend_name, {{"time_limit_ms", overtake::io::NumberText(flags->time_limit_ms)}});
  const Instance& instance = point->scenes[scene];
  SceneResult& result = point->results[backend_name][scene];
  for (auto _ : state) {
    const auto solution = backend->Solve(instance);
    benchmark::DoNotOptimize(solution.objective);
    result.ms.push_back(solution.solve_time_ms);
    result.nodes = solution.nodes;
    result.qps = solution.stats.qps_solved;
    result.status = solution.status;
    result.limited = result.limited || StoppedByLimit(solution, flags->time_limit_ms);
  }
  state.counters["nodes"] = static_cast<double>(result.nodes);
}

PointSummary Summarize(const Point& point, const std::vector<SceneResult>& results) {
  PointSummary out;
  out.value = point.value;
  out.horizon = point.scenes.front().horizon;
  out.dt = point.scenes.front().dt;
  out.vehicles = static_cast<int>(point.scenes.front().vehicles.size());
  out.scenes = results.size();
  std::vector<double> med, nodes, qps, per_qp;
  for (const SceneResult& r : results) {
    if (r.ms.empty()) continue;
    const double m = Percentile(r.ms, 0.5);
    med.push_back(m);
    nodes.push_back(static_cast<double>(r.nodes));
    qps.push_back(static_cast<double>(r.qps));
    if (r.qps > 0) per_qp.push_back(m / static_cast<double>(r.qps));
    ++out.statuses[r.status];
    out.limit += r.limited;
    const bool answer = overtake::solvers::HasPlan(r.status) || r.status == Status::kInfeasible;
    out.solved += answer && !r.limited;
  }
  out.scenes = med.size();
  if (med.empty()) return out;
  out.median_ms = Percentile(med, 0.5);
  out.p90_ms = Percentile(med, 0.9);
  out.p99_ms = Percentile(med, 0.99);
  out.max_ms = Percentile(med, 1.0);
  out.nodes = Percentile(nodes, 0.5);
  out.qps = Percentile(qps, 0.5);
  out.ms_per_qp = Percentile(per_qp, 0.5);
  return out;
}

// x of a point in the fits: H on the horizon axes, n + 1 on the vehicle axis (n = 0 is a point).
double FitX(ts::ScalingAxis axis, int value) { return axis == ts::ScalingAxis::kVehicles ? value + 1.0 : value; }

Fit LogLogFit(ts::ScalingAxis axis, const std::vector<PointSummary>& points, double PointSummary::*field) {
  std::vector<double> x, y;
  for (const PointSummary& p : points) {
    if (p.limited() || p.scenes == 0 || !(p.*field > 0.0)) continue;
    x.push_back(std::log(FitX(axis, p.value)));
    y.push_back(std::log(p.*field));
  }
  Fit fit{std::nullopt, static_cast<int>(x.size())};
  if (x.size() < 2) return fit;
  // slope = sum (x - x̄)(y - ȳ) / sum (x - x̄)²
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / x.size(), my += y[i] / x.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  if (sxx > 0) fit.slope = sxy / sxx;
  return fit;
}

std::string Num(double x) { return overtake::io::CsvRounded(x, 6); }
std::string FitText(const Fit& f) { return f.slope ? overtake::io::CsvRounded(*f.slope, 3) : ""; }
nlohmann::json FitJson(const Fit& f) {
  return {{"slope", f.slope ? nlohmann::json(*f.slope) : nlohmann::json(nullptr)}, {"points", f.points}};
}

struct BackendFits {
  Fit time, nodes, ms_per_qp;
};

// Prints and writes one axis; returns its fits by backend.
std::map<std::string, BackendFits> ReportAxis(const Flags& flags, const Axis& axis) {
  const std::string name(ts::ToString(axis.axis));
  const bool vehicles = axis.axis == ts::ScalingAxis::kVehicles;
  const char* x_name = vehicles ? "n" : "H";
  std::printf("\n== %s (%s), per-scene median solve time (ms) over %d scenes, limit %g ms per solve ==\n",
              name.c_str(), vehicles ? "n vehicles, H = 20" : "H", flags.scenes, flags.time_limit_ms);
  std::printf("%-12s %4s %7s %9s %9s %9s %9s %8s %7s %9s %-26s %5s %6s\n", "backend", x_name, "dt", "median", "p90",
              "p99", "max", "nodes", "qps", "ms/qp", "statuses", "limit", "solved");
  std::vector<std::string> header{"backend", "value", "horizon", "dt", "vehicles", "scenes", "median_ms",
                                  "p90_ms", "p99_ms", "max_ms", "nodes_median", "qps_median", "ms_per_qp_median"};
  for (Status s : kStatuses) header.push_back(std::string(overtake::solvers::ToString(s)));
  for (const char* h : {"limit", "solved", "limited"}) header.push_back(h);
  overtake::io::CsvFile csv(flags.out / (name + ".csv"), header);
  overtake::io::CsvFile scenes_csv(flags.out / (name + "_scenes.csv"),
                                   {"backend", "value", "seed", "median_ms", "solves", "nodes", "qps", "status", "limit"});
  nlohmann::json doc{{"axis", name},
                     {"fit_x", vehicles ? "log(n + 1)" : "log(H)"},
                     {"scenes", flags.scenes},
                     {"time_limit_ms", flags.time_limit_ms},
                     {"control_budget_ms", kControlBudgetMs},
                     {"backends", nlohmann::json::object()}};
  std::map<std::string, BackendFits> fits;
  for (const std::string& backend : flags.backends) {
    std::vector<PointSummary> summaries;
    for (const Point& point : axis.points) {
      const auto it = point.results.find(backend);
      if (it == point.results.end()) continue;
      const PointSummary summary = Summarize(point, it->second);
      if (summary.scenes > 0) summaries.push_back(summary);
      for (std::size_t k = 0; k < it->second.size(); ++k) {
        const SceneResult& r = it->second[k];
        if (r.ms.empty()) continue;
        scenes_csv.Row({backend, std::to_string(point.value), std::to_string(k), Num(Percentile(r.ms, 0.5)),
                        std::to_string(r.ms.size()), std::to_string(r.nodes), std::to_string(r.qps),
                        std::string(overtake::solvers::ToString(r.status)), r.limited ? "1" : "0"});
      }
    }
    if (summaries.empty()) continue;
    nlohmann::json points = nlohmann::json::array();
    for (const PointSummary& p : summaries) {
      std::string statuses;
      std::vector<std::string> row{backend,         std::to_string(p.value), std::to_string(p.horizon), Num(p.dt),
                                   std::to_string(p.vehicles), std::to_string(p.scenes), Num(p.median_ms),
                                   Num(p.p90_ms), Num(p.p99_ms), Num(p.max_ms), Num(p.nodes), Num(p.qps),
                                   Num(p.ms_per_qp)};
      nlohmann::json counts = nlohmann::json::object();
      for (Status s : kStatuses) {
        const int c = p.statuses.count(s) ? p.statuses.at(s) : 0;
        row.push_back(std::to_string(c));
        counts[std::string(overtake::solvers::ToString(s))] = c;
        if (c == 0) continue;
        if (!statuses.empty()) statuses += ' ';
        statuses.append(overtake::solvers::ToString(s)).append(":").append(std::to_string(c));
      }
      row.insert(row.end(), {std::to_string(p.limit), std::to_string(p.solved), p.limited() ? "1" : "0"});
      csv.Row(row);
      points.push_back({{"value", p.value},       {"horizon", p.horizon},     {"dt", p.dt},
                        {"vehicles", p.vehicles}, {"scenes", p.scenes},       {"median_ms", p.median_ms},
                        {"p90_ms", p.p90_ms},     {"p99_ms", p.p99_ms},       {"max_ms", p.max_ms},
                        {"nodes_median", p.nodes}, {"qps_median", p.qps},     {"ms_per_qp_median", p.ms_per_qp},
                        {"statuses", counts},     {"limit", p.limit},         {"solved", p.solved},
                        {"limited", p.limited()}});
      std::printf("%-12s %4d %7.4g %s%8.4g %9.4g %9.4g %9.4g %8.0f %7.0f %9.4f %-26s %5d %3d/%-3zu\n", backend.c_str(),
                  p.value, p.dt, p.limited() ? ">" : " ", p.median_ms, p.p90_ms, p.p99_ms, p.max_ms, p.nodes, p.qps,
                  p.ms_per_qp, statuses.c_str(), p.limit, p.solved, p.scenes);
    }
    BackendFits& f = fits[backend];
    f.time = LogLogFit(axis.axis, summaries, &PointSummary::median_ms);
    f.nodes = LogLogFit(axis.axis, summaries, &PointSummary::nodes);
    f.ms_per_qp = LogLogFit(axis.axis, summaries, &PointSummary::ms_per_qp);
    doc["backends"][backend] = {{"points", points},
                                {"exponent_time", FitJson(f.time)},
                                {"exponent_nodes", FitJson(f.nodes)},
                                {"exponent_ms_per_qp", FitJson(f.ms_per_qp)}};
  }
  std::printf("(median of the per-scene medians; '>' marks a point where at least half of the scenes hit the\n"
              " limit: a lower bound, left out of the fits, which stops once half of its scenes have hit it;\n"
              " statuses count every scene run; solved = a plan or a proof of infeasibility, not stopped by a\n"
              " limit, out of the scenes run)\n");
  std::printf("Growth exponents, least-squares slope against %s over the points not limited:\n", vehicles ? "log(n + 1)" : "log(H)");
  std::printf("%-12s %10s %10s %10s %7s\n", "backend", "time", "nodes", "ms/QP", "points");
  for (const auto& [backend, f] : fits)
    std::printf("%-12s %10s %10s %10s %7d\n", backend.c_str(), FitText(f.time).c_str(), FitText(f.nodes).c_str(),
                FitText(f.ms_per_qp).c_str(), f.time.points);
  csv.Commit();
  scenes_csv.Commit();
  overtake::io::AtomicWriteFile(flags.out / (name + ".json"), doc.dump(2) + "\n");
  return fits;
}

bool ParseFlag(const std::string& arg, Flags* flags) {
  const auto value = [&](const char* key) -> std::optional<std::string> {
    const std::string prefix = std::string("--") + key + "=";
    if (arg.rfind(prefix, 0) != 0) return std::nullopt;
    return arg.substr(prefix.size());
  };
  if (auto v = value("backends")) flags->backends = overtake::bench::SplitCommaList(*v);
  else if (auto v = value("axes")) {
    flags->axes.clear();
    for (const std::string& a : overtake::bench::SplitCommaList(*v)) {
      const auto axis = ts::ScalingAxisFromString(a);
      if (!axis) throw std::invalid_argument("--axes: unknown axis " + a);
      flags->axes.push_back(*axis);
    }
  } else if (auto v = value("scenes")) flags->scenes = std::stoi(*v);
  else if (auto v = value("time_limit_ms")) flags->time_limit_ms = std::stod(*v);
  else if (auto v = value("out")) flags->out = *v;
  else if (auto v = value("vehicles")) flags->scene.vehicles = std::stoi(*v);
  else if (auto v = value("scenes_after_limit")) flags->scenes_after_limit = std::stoi(*v);
  else return false;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  static Flags flags;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help") {
      std::printf("scaling_benchmark [--axes=%s,%s,%s] [--backends=a,b] [--scenes=10] [--time_limit_ms=2000]\n"
                  "                  [--scenes_after_limit=2] [--vehicles=4 (n on the horizon axes)]\n"
                  "                  [--out=out/bench/scaling] [benchmark flags]\n",
                  std::string(ts::ToString(ts::ScalingAxis::kHorizonFixedSeconds)).c_str(),
                  std::string(ts::ToString(ts::ScalingAxis::kHorizonFixedStep)).c_str(),
                  std::string(ts::ToString(ts::ScalingAxis::kVehicles)).c_str());
    }
    if (!ParseFlag(arg, &flags)) rest.push_back(argv[i]);
  }
  if (flags.scenes < 1 || !(flags.time_limit_ms > 0)) {
    std::fprintf(stderr, "--scenes must be >= 1 and --time_limit_ms > 0\n");
    return 2;
  }
  const auto known = overtake::solvers::ListBackends();
  std::erase_if(flags.backends, [&](const std::string& b) {
    return std::none_of(known.begin(), known.end(), [&](const auto& k) { return k.name == b; });
  });
  static std::vector<Axis> axes;
  for (ts::ScalingAxis a : flags.axes) {
    Axis axis{a, {}};
    for (int value : ts::DefaultScalingPoints(a)) {
      Point point{value, {}, {}};
      for (int seed = 0; seed < flags.scenes; ++seed) point.scenes.push_back(ts::ScalingInstance(a, value, seed, flags.scene));
      axis.points.push_back(std::move(point));
    }
    axes.push_back(std::move(axis));
  }
  for (Axis& axis : axes) {
    for (const std::string& backend : flags.backends) {
      for (std::size_t i = 0; i < axis.points.size(); ++i) {
        Point& point = axis.points[i];
        point.results[backend].resize(point.scenes.size());
        for (int k = 0; k < static_cast<int>(point.scenes.size()); ++k)
          benchmark::RegisterBenchmark(("BM_Scaling/" + std::string(ts::ToString(axis.axis)) + "/" + backend + "/" +
                                        std::to_string(point.value) + "/" + std::to_string(k))
                                           .c_str(),
                                       SolveScene, &flags, backend, &axis, i, k)
              ->Unit(benchmark::kMillisecond);
      }
    }
  }
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fs::create_directories(flags.out);
  std::vector<std::string> header{"axis", "fit_x", "backend", "exponent_time", "exponent_nodes", "exponent_ms_per_qp", "points"};
  std::vector<std::vector<std::string>> rows;
  for (const Axis& axis : axes) {
    for (const auto& [backend, f] : ReportAxis(flags, axis))
      rows.push_back({std::string(ts::ToString(axis.axis)), axis.axis == ts::ScalingAxis::kVehicles ? "log(n+1)" : "log(H)",
                      backend, FitText(f.time), FitText(f.nodes), FitText(f.ms_per_qp), std::to_string(f.time.points)});
  }
  overtake::io::WriteCsvFile(flags.out / "exponents.csv", header, rows);
  return 0;
}
