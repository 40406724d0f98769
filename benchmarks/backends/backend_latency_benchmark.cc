// Solve latency of the backends on instance sets (default: data/instances, the generated
// set, and data/sim-instances/h20, instances dumped from closed-loop runs; more with
// --instances=DIR, and --backends=a,b to choose backends).
//
// Google Benchmark times one solve of each instance per backend (BM_Solve/<backend>/<i>);
// after the run a table gives, per backend and set, the distribution over instances of the
// per-instance median time: median, p90, p99, max, nodes per solve, and ratios to `bnb`
// measured in the same run, with p99 against the 500 ms control budget.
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
    sample.status = std::string(overtake::solvers::ToString(solution.status));
  }
  state.counters["nodes"] = static_cast<double>(sample.nodes);
}

void PrintSummary() {
  std::printf("\nPer-instance median solve time (ms), distribution over instances\n");
  std::printf("%-12s %-20s %5s %9s %9s %9s %9s %8s %8s %10s %12s\n", "backend", "set", "n", "median", "p90",
              "p99", "max", "nodes50", "optimal", "x bnb p50", "p99/budget");
  std::map<std::string, double> bnb_median;
  for (const auto& [set, samples] : g_samples["bnb"]) {
    std::vector<double> med;
    for (const Sample& s : samples) med.push_back(Percentile(s.ms, 0.5));
    bnb_median[set] = Percentile(med, 0.5);
  }
  for (const auto& [backend, sets] : g_samples) {
    for (const auto& [set, samples] : sets) {
      std::vector<double> med, nodes;
      int optimal = 0;
      for (const Sample& s : samples) {
        med.push_back(Percentile(s.ms, 0.5));
        nodes.push_back(static_cast<double>(s.nodes));
        optimal += s.status == "optimal" || s.status == "infeasible";
      }
      const double p50 = Percentile(med, 0.5), p99 = Percentile(med, 0.99);
      const double ratio = bnb_median.count(set) && bnb_median[set] > 0 ? p50 / bnb_median[set] : 0.0;
      std::printf("%-12s %-20s %5zu %9.4f %9.4f %9.4f %9.4f %8.0f %4d/%-3zu %10.1f %12.2e\n", backend.c_str(),
                  set.c_str(), samples.size(), p50, Percentile(med, 0.9), p99,
                  *std::max_element(med.begin(), med.end()), Percentile(nodes, 0.5), optimal, samples.size(), ratio,
                  p99 / kControlBudgetMs);
    }
  }
  std::printf("(optimal counts proven statuses: optimal or infeasible; 'x bnb p50' is the median ratio to bnb)\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<fs::path> dirs{OVERTAKE_DATA_DIR "/instances", OVERTAKE_DATA_DIR "/sim-instances/h20"};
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
