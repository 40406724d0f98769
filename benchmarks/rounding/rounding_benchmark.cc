// Latency and optimality gap of the relaxation-rounding backends against `bnb` on the
// instance set data/instances/*.json (or the directory in $OVERTAKE_INSTANCES).
//
// The Google Benchmark part times one solve per iteration, cycling through the set, for each
// backend. After it, a summary pass solves every instance once per backend (after one
// warm-up solve) and prints, per backend: median and p99 of solve_time_ms, median and p99
// of the relative gap (objective - optimum) / max(1, |optimum|) over the instances where bnb
// is optimal and the backend found a plan, the success rate (plans found / instances bnb
// proved feasible), and the status counts. `--summary_only` skips the timing part.
// Backend settings: OVERTAKE_ROUND_SET="consistent_sides=false,threshold_sweep=repair" applies to both;
// OVERTAKE_ROUND_VERBOSE=1 prints one line per instance and backend.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/instance_io.h"
#include "solvers/registry.h"

namespace {

using overtake::formulation::Instance;
namespace solvers = overtake::solvers;

const std::vector<std::string> kBackends = {"bnb", "ipopt-round", "nlopt-round"};

struct InstanceFile {
  std::string name;
  Instance instance;
};

std::vector<InstanceFile>& Instances() {
  static std::vector<InstanceFile> files = [] {
    std::vector<InstanceFile> out;
    const char* env = std::getenv("OVERTAKE_INSTANCES");
    const std::filesystem::path dir = env ? env : OVERTAKE_INSTANCE_DIR;
    if (!std::filesystem::is_directory(dir)) return out;
    std::vector<std::filesystem::path> paths;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.path().extension() == ".json") paths.push_back(entry.path());
    std::sort(paths.begin(), paths.end());
    for (const auto& p : paths) {
      try {
        out.push_back({p.filename().string(), overtake::formulation::ReadInstanceFile(p)});
      } catch (const std::exception& e) {
        std::fprintf(stderr, "skipping %s: %s\n", p.c_str(), e.what());
      }
    }
    return out;
  }();
  return files;
}

solvers::SettingValues ValuesFor(const std::string& backend) {
  solvers::SettingValues values;
  if (backend == "bnb") return values;
  const char* env = std::getenv("OVERTAKE_ROUND_SET");
  if (!env) return values;
  std::string text = env;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    const std::size_t eq = item.find('=');
    if (eq != std::string::npos) values[item.substr(0, eq)] = item.substr(eq + 1);
    start = end + 1;
  }
  return values;
}

void BM_Solve(benchmark::State& state, const std::string& backend_name) {
  const auto& files = Instances();
  if (files.empty()) {
    state.SkipWithError("no instances in data/instances");
    return;
  }
  auto backend = solvers::Create(backend_name, ValuesFor(backend_name));
  std::size_t next = 0;
  std::int64_t plans = 0;
  for (auto _ : state) {
    const solvers::Solution s = backend->Solve(files[next].instance);
    benchmark::DoNotOptimize(s.objective);
    plans += solvers::HasPlan(s.status);
    next = (next + 1) % files.size();
  }
  state.counters["plans_per_solve"] = benchmark::Counter(static_cast<double>(plans) / state.iterations());
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  // Nearest-rank quantile: the smallest value with at least q of the sample at or below it.
  const std::size_t rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

void PrintSummary() {
  const auto& files = Instances();
  if (files.empty()) return;
  std::map<std::string, std::vector<solvers::Solution>> results;
  for (const std::string& name : kBackends) {
    auto backend = solvers::Create(name, ValuesFor(name));
    backend->Solve(files.front().instance);  // warm-up (first-call allocations, Ipopt's libraries)
    for (const auto& f : files) results[name].push_back(backend->Solve(f.instance));
  }
  const auto& reference = results["bnb"];
  if (std::getenv("OVERTAKE_ROUND_VERBOSE")) {
    for (std::size_t i = 0; i < files.size(); ++i)
      for (const std::string& name : kBackends)
        std::printf("%s %s\n", files[i].name.c_str(), results[name][i].BriefReport().c_str());
  }
  int feasible = 0, optimal = 0;
  for (const auto& r : reference) {
    feasible += solvers::HasPlan(r.status);
    optimal += r.status == solvers::Status::kOptimal;
  }
  std::printf("\nSummary on %zu instances (bnb: %d optimal, %d with a plan, %zu without)\n", files.size(), optimal,
              feasible, files.size() - static_cast<std::size_t>(feasible));
  std::printf("%-12s %9s %9s %9s %10s %10s %9s %9s %8s  %s\n", "backend", "t_med_ms", "t_p99_ms", "t_max_ms",
              "gap_med_%", "gap_p99_%", "gap_max_%", "success", "bound_ok", "statuses");
  for (const std::string& name : kBackends) {
    const auto& rs = results[name];
    std::vector<double> times, gaps;
    int found = 0, bound_violations = 0;
    std::map<std::string, int> statuses;
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const auto& r = rs[i];
      const auto& ref = reference[i];
      times.push_back(r.solve_time_ms);
      ++statuses[std::string(solvers::ToString(r.status))];
      if (solvers::HasPlan(ref.status) && solvers::HasPlan(r.status)) ++found;
      if (ref.status == solvers::Status::kOptimal) {
        if (solvers::HasPlan(r.status))
          gaps.push_back(100.0 * (r.objective - ref.objective) / std::max(1.0, std::abs(ref.objective)));
        if (r.bound && *r.bound > ref.objective + 1e-6 + 1e-6 * std::abs(ref.objective)) ++bound_violations;
      }
    }
    std::string status_text;
    for (const auto& [s, n] : statuses) status_text += s + ":" + std::to_string(n) + " ";
    char success[32];
    std::snprintf(success, sizeof success, "%d/%d", found, feasible);
    std::printf("%-12s %9.3f %9.3f %9.3f %10.3f %10.3f %9.3f %9s %8s  %s\n", name.c_str(), Quantile(times, 0.5),
                Quantile(times, 0.99), Quantile(times, 1.0), Quantile(gaps, 0.5), Quantile(gaps, 0.99),
                Quantile(gaps, 1.0), success, bound_violations == 0 ? "yes" : std::to_string(bound_violations).c_str(),
                status_text.c_str());
  }
  std::printf("gap = (objective - bnb optimum) / max(1, |optimum|) over instances where bnb is optimal and the\n"
              "backend found a plan; success = plans found / instances where bnb found a plan; bound_ok = no\n"
              "reported bound above the bnb optimum (+1e-6 abs/rel).\n");
}

}  // namespace

int main(int argc, char** argv) {
  bool summary_only = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--summary_only") == 0) summary_only = true;
    else args.push_back(argv[i]);
  }
  int count = static_cast<int>(args.size());
  for (const std::string& name : kBackends)
    benchmark::RegisterBenchmark(("solve/" + name).c_str(), BM_Solve, name)->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&count, args.data());
  if (!summary_only) benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  PrintSummary();
  return 0;
}
