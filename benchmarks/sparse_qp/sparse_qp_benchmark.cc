// Dense vs sparse node-QP path in `bnb` over the horizon: the same scenes, the same 10 s of
// prediction, H in {10, 20, 40, 80, 160} steps (Ts = 10 s / H).
//
// The scenes are data/instances (H = 20, Ts = 0.5 s) resampled: every vehicle's predicted
// positions and speeds are interpolated linearly in time onto the finer or coarser grid, the
// ego and the limits kept. BM_Bnb/<path>/<H>/<i> times whole bnb solves (solve_time_ms, wall),
// capped at --node_limit nodes (a few scenes grow trees of 10^5 nodes at H = 80) so that both
// paths do the same bounded work;
// dense and sparse of one instance run back to back so that machine load hits both alike.
// After the run a table gives per H and path the median and p99 over instances of the
// per-instance median time, the ratio sparse / dense of the medians and the median of the
// per-instance ratios, all measured in this run, and the crossover: the least H at which the
// sparse path's median is below the dense one's ("none" when it loses everywhere).
//
//   sparse_qp_benchmark [--instances=N (default: all)] [--min_horizon=10] [--max_horizon=160] [--node_limit=20000]
//                       [google benchmark flags]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "benchmarks/common/bench_support.h"
#include "formulation/instance_io.h"
#include "solvers/registry.h"

namespace {

namespace fs = std::filesystem;
using overtake::formulation::Instance;

constexpr double kHorizonSeconds = 10.0;
const int kHorizons[] = {10, 20, 40, 80, 160};
const char* kPaths[] = {"dense", "sparse"};

struct Sample {
  std::vector<double> ms;
  std::string status, message;
  double objective = 0.0;
  std::int64_t nodes = 0;
};
// g_samples[H][path][instance]
std::map<int, std::map<std::string, std::vector<Sample>>> g_samples;
std::map<int, std::vector<Instance>> g_instances;

// Linear interpolation of x(0..H0) given on t = k dt0 at time t.
double Interpolate(const std::vector<double>& x, double dt0, double t) {
  const double k = std::clamp(t / dt0, 0.0, static_cast<double>(x.size() - 1));
  const auto lo = static_cast<std::size_t>(std::floor(k));
  const std::size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (k - lo) * (x[hi] - x[lo]);
}

Instance Resample(const Instance& in, int horizon) {
  Instance out = in;
  out.horizon = horizon;
  out.dt = kHorizonSeconds / horizon;
  for (std::size_t p = 0; p < in.vehicles.size(); ++p) {
    out.vehicles[p].s.resize(horizon + 1);
    out.vehicles[p].v.resize(horizon + 1);
    for (int k = 0; k <= horizon; ++k) {
      out.vehicles[p].s[k] = Interpolate(in.vehicles[p].s, in.dt, k * out.dt);
      out.vehicles[p].v[k] = std::max(0.0, Interpolate(in.vehicles[p].v, in.dt, k * out.dt));
    }
  }
  return out;
}

std::vector<Instance> LoadBase(int count) {
  const std::vector<fs::path> files = overtake::bench::JsonFiles(fs::path(OVERTAKE_DATA_DIR) / "instances");
  std::vector<Instance> out;
  // Every k-th file, so that a small count still spans the set.
  const std::size_t stride = std::max<std::size_t>(1, files.size() / std::max(count, 1));
  for (std::size_t i = 0; i < files.size() && static_cast<int>(out.size()) < count; i += stride) {
    const Instance instance = overtake::formulation::ReadInstanceFile(files[i]);
    if (std::abs(instance.horizon * instance.dt - kHorizonSeconds) < 1e-9) out.push_back(instance);
  }
  return out;
}

int g_node_limit = 20000;

void SolveOne(benchmark::State& state, const std::string& path, int horizon, int index) {
  auto backend = overtake::solvers::Create(
      "bnb", {{"qp", path}, {"time_limit_ms", "1e9"}, {"node_limit", std::to_string(g_node_limit)}});
  const Instance& instance = g_instances[horizon][index];
  Sample& sample = g_samples[horizon][path][index];
  for (auto _ : state) {
    const auto solution = backend->Solve(instance);
    benchmark::DoNotOptimize(solution.objective);
    sample.ms.push_back(solution.solve_time_ms);
    sample.status = std::string(overtake::solvers::ToString(solution.status));
    sample.message = solution.message;
    sample.objective = solution.objective;
    sample.nodes = solution.nodes;
  }
  state.counters["nodes"] = static_cast<double>(sample.nodes);
}

using overtake::bench::Percentile;

void PrintSummary() {
  std::printf("\nbnb solve time (ms, wall; node limit %d) per instance: median of its runs; then over instances\n",
              g_node_limit);
  std::printf("%5s %9s %5s %10s %10s %10s %10s %10s %10s %12s %9s\n", "H", "Ts", "n", "dense p50", "dense p99",
              "sparse p50", "sparse p99", "nodes p50", "ratio p50", "ratio/inst", "disagree");
  int crossover = 0;
  std::vector<std::string> disagreements;
  for (const auto& [horizon, paths] : g_samples) {
    const auto& dense = paths.at("dense");
    const auto& sparse = paths.at("sparse");
    std::vector<double> d, s, ratio, nodes;
    int disagree = 0;
    for (std::size_t i = 0; i < dense.size(); ++i) {
      if (dense[i].ms.empty() || sparse[i].ms.empty()) continue;
      d.push_back(Percentile(dense[i].ms, 0.5));
      s.push_back(Percentile(sparse[i].ms, 0.5));
      ratio.push_back(s.back() / d.back());
      nodes.push_back(static_cast<double>(dense[i].nodes));
      const bool same = dense[i].status == sparse[i].status &&
                        (dense[i].status != "optimal" ||
                         std::abs(dense[i].objective - sparse[i].objective) <= 4e-6 * std::max(1.0, std::abs(dense[i].objective)));
      disagree += same ? 0 : 1;
      if (!same)
        disagreements.push_back("H " + std::to_string(horizon) + " #" + std::to_string(i) + ": dense " + dense[i].status +
                                " " + std::to_string(dense[i].objective) + " (" + std::to_string(dense[i].nodes) +
                                " nodes), sparse " + sparse[i].status + " " + std::to_string(sparse[i].objective) + " (" +
                                std::to_string(sparse[i].nodes) + " nodes) " + sparse[i].message);
    }
    const double d50 = Percentile(d, 0.5), s50 = Percentile(s, 0.5);
    std::printf("%5d %9.4f %5zu %10.3f %10.3f %10.3f %10.3f %10.0f %10.2f %12.2f %9d\n", horizon,
                kHorizonSeconds / horizon, d.size(), d50, Percentile(d, 0.99), s50, Percentile(s, 0.99),
                Percentile(nodes, 0.5), s50 / d50, Percentile(ratio, 0.5), disagree);
    if (crossover == 0 && s50 < d50) crossover = horizon;
  }
  for (const std::string& d : disagreements) std::printf("disagreement: %s\n", d.c_str());
  if (crossover > 0) std::printf("crossover: sparse median below dense from H = %d on (of the horizons measured)\n", crossover);
  else std::printf("crossover: none (the sparse path's median is above the dense one's at every H measured)\n");
}

int TakeIntFlag(int* argc, char** argv, const char* name, int fallback) {
  const std::string prefix = std::string("--") + name + "=";
  int value = fallback;
  int out = 1;
  for (int i = 1; i < *argc; ++i) {
    if (std::strncmp(argv[i], prefix.c_str(), prefix.size()) == 0) value = std::atoi(argv[i] + prefix.size());
    else argv[out++] = argv[i];
  }
  *argc = out;
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  const int count = TakeIntFlag(&argc, argv, "instances", 1000);
  g_node_limit = TakeIntFlag(&argc, argv, "node_limit", g_node_limit);
  const int max_horizon = TakeIntFlag(&argc, argv, "max_horizon", 160);
  const int min_horizon = TakeIntFlag(&argc, argv, "min_horizon", 10);
  const std::vector<Instance> base = LoadBase(count);
  for (const int horizon : kHorizons) {
    if (horizon > max_horizon || horizon < min_horizon) continue;
    for (const Instance& instance : base) g_instances[horizon].push_back(Resample(instance, horizon));
    for (const char* path : kPaths) g_samples[horizon][path].resize(base.size());
    // Fewer repetitions where one solve takes long.
    const int iterations = horizon <= 20 ? 5 : horizon <= 40 ? 3 : horizon <= 80 ? 2 : 1;
    for (std::size_t i = 0; i < base.size(); ++i)
      for (const char* path : kPaths)
        benchmark::RegisterBenchmark(("BM_Bnb/" + std::string(path) + "/" + std::to_string(horizon) + "/" +
                                      std::to_string(i)).c_str(),
                                     SolveOne, std::string(path), horizon, static_cast<int>(i))
            ->Iterations(iterations)
            ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  PrintSummary();
  return 0;
}
