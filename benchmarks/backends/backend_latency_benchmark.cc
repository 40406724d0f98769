// Solve latency of the backends on instance sets (the generated set, closed-loop dumps and
// the dense and hard sets; more with --instances=DIR, and --backends=a,b to choose backends).
//
// Google Benchmark times one solve of each instance per backend (BM_Solve/<backend>/<i>);
// after the run a table gives, per backend and set, the distribution over instances of the
// per-instance median time: median, p90, p99, max, the p99 and max of each instance's first
// solve on a fresh backend (what the closed loop sees after a cold start), nodes and QP
// iterations per solve, and ratios to `bnb` measured in the same run, with p99 against the
// 500 ms control budget. Sets by default: data/instances, data/sim-instances/h20 and
// data/dense/{sim,random,hard,hard-safe,hard-paper}.
#include <algorithm>
#include <cstdio>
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
using overtake::bench::Percentile;
using overtake::formulation::Instance;

constexpr double kControlBudgetMs = 500.0;

struct InstanceSet {
  std::string name;
  std::vector<Instance> instances;
};

struct Sample {
  std::vector<double> ms;  // every timed solve
  std::int64_t nodes = 0;
  std::int64_t qp_iterations = 0;
  std::string status;
};

// samples[backend][set][instance]
std::map<std::string, std::map<std::string, std::vector<Sample>>> g_samples;

InstanceSet LoadSet(const fs::path& dir) {
  InstanceSet set{(dir.parent_path().filename() / dir.filename()).string(), {}};
  for (const auto& f : overtake::bench::JsonFiles(dir)) set.instances.push_back(overtake::formulation::ReadInstanceFile(f));
  return set;
}

void SolveOne(benchmark::State& state, const std::string& backend_name, const InstanceSet* set, int index) {
  auto backend = overtake::solvers::Create(backend_name);
  const Instance& instance = set->instances[index];
  Sample& sample = g_samples[backend_name][set->name][index];
  for (auto _ : state) {
    const auto solution = backend->Solve(instance);
    benchmark::DoNotOptimize(solution.objective);
    sample.ms.push_back(solution.solve_time_ms);
    sample.nodes = solution.nodes;
    sample.qp_iterations = solution.stats.qp_iterations;
    sample.status = std::string(overtake::solvers::ToString(solution.status));
  }
  state.counters["nodes"] = static_cast<double>(sample.nodes);
}

// The instances of one backend and set that ran (a --benchmark_filter may leave some out).
std::vector<const Sample*> Ran(const std::vector<Sample>& samples) {
  std::vector<const Sample*> ran;
  for (const Sample& s : samples)
    if (!s.ms.empty()) ran.push_back(&s);
  return ran;
}

void PrintSummary() {
  std::printf("\nPer-instance median solve time (ms), distribution over instances\n");
  std::printf("%-12s %-20s %5s %9s %9s %9s %9s %9s %9s %8s %8s %8s %10s %12s\n", "backend", "set", "n", "median", "p90",
              "p99", "max", "cold p99", "cold max", "nodes50", "qpit50", "optimal", "x bnb p50", "p99/budget");
  std::map<std::string, double> bnb_median;
  for (const auto& [set, samples] : g_samples["bnb"]) {
    std::vector<double> med;
    for (const Sample* s : Ran(samples)) med.push_back(Percentile(s->ms, 0.5));
    bnb_median[set] = Percentile(med, 0.5);
  }
  for (const auto& [backend, sets] : g_samples) {
    for (const auto& [set, samples] : sets) {
      const std::vector<const Sample*> ran = Ran(samples);
      if (ran.empty()) continue;
      std::vector<double> med, cold, nodes, iterations;
      int optimal = 0;
      for (const Sample* s : ran) {
        med.push_back(Percentile(s->ms, 0.5));
        cold.push_back(s->ms.front());
        nodes.push_back(static_cast<double>(s->nodes));
        iterations.push_back(static_cast<double>(s->qp_iterations));
        optimal += s->status == "optimal" || s->status == "infeasible";
      }
      const double p50 = Percentile(med, 0.5), p99 = Percentile(med, 0.99);
      const double ratio = bnb_median.count(set) && bnb_median[set] > 0 ? p50 / bnb_median[set] : 0.0;
      std::printf("%-12s %-20s %5zu %9.4f %9.4f %9.4f %9.4f %9.4f %9.4f %8.0f %8.0f %4d/%-3zu %10.1f %12.2e\n",
                  backend.c_str(), set.c_str(), ran.size(), p50, Percentile(med, 0.9), p99,
                  *std::max_element(med.begin(), med.end()), Percentile(cold, 0.99),
                  *std::max_element(cold.begin(), cold.end()), Percentile(nodes, 0.5), Percentile(iterations, 0.5), optimal, ran.size(), ratio, p99 / kControlBudgetMs);
    }
  }
  std::printf("(optimal counts proven statuses: optimal or infeasible; cold: each instance's first solve on a\n"
              " fresh backend; qpit50 the median QP iterations per solve; 'x bnb p50' is the median ratio to bnb)\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<fs::path> dirs{OVERTAKE_DATA_DIR "/instances", OVERTAKE_DATA_DIR "/sim-instances/h20",
                             OVERTAKE_DATA_DIR "/dense/sim", OVERTAKE_DATA_DIR "/dense/random",
                             OVERTAKE_DATA_DIR "/dense/hard",      OVERTAKE_DATA_DIR "/dense/hard-safe",
                             OVERTAKE_DATA_DIR "/dense/hard-paper"};
  std::vector<std::string> backends{"bnb", "enum", "ipopt-round", "nlopt-round"};
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--instances=", 0) == 0) dirs.push_back(arg.substr(12));
    else if (arg.rfind("--backends=", 0) == 0) backends = overtake::bench::SplitCommaList(arg.substr(11));
    else rest.push_back(argv[i]);
  }
  static std::vector<InstanceSet> sets;
  for (const auto& d : dirs) sets.push_back(LoadSet(d));
  for (const std::string& backend : backends) {
    const auto known = overtake::solvers::ListBackends();
    if (std::none_of(known.begin(), known.end(), [&](const auto& b) { return b.name == backend; })) continue;
    for (const InstanceSet& set : sets) {
      g_samples[backend][set.name].resize(set.instances.size());
      for (int i = 0; i < static_cast<int>(set.instances.size()); ++i)
        benchmark::RegisterBenchmark(("BM_Solve/" + backend + "/" + set.name + "/" + std::to_string(i)).c_str(),
                                     SolveOne, backend, &set, i)
            ->Unit(benchmark::kMicrosecond);
    }
  }
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  PrintSummary();
  return 0;
}
