// Time per ActiveSetSolver::Solve on the overtaking MPC's speed-plan QP: horizon H = n, 0..6
// vehicle rows Ts * (prefix sum of u) <= c or >= c, smooth weight gamma3 in {0 (LP), 0.5}.
// Modes, the branch-and-bound situations:
//   0 factorize: cold, Hessian cache invalidated before each solve (first node of an MPC solve)
//   1 cold:      cold, Hessian cached (P is the same in every node)
//   2 warm:      Hessian cached, warm start from the parent's working set (the parent: the last
//                vehicle row switched off)
// Counters: iterations (working-set changes), proximal (outer iterations, LP only), active rows,
// and p50_us / p99_us: percentiles of the individual solve times (steady clock around each).
// Medians: run with --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.
#include <algorithm>
#include <chrono>
#include <vector>

#include <benchmark/benchmark.h>

#include "solvers/qp/active_set_solver.h"
#include "tests/qp/random_qp.h"

namespace overtake::qp {
namespace {

void BM_MpcQp(benchmark::State& state) {
  const int horizon = static_cast<int>(state.range(0));
  const int vehicle_rows = static_cast<int>(state.range(1));
  const int mode = static_cast<int>(state.range(2));
  const double smooth = state.range(3) == 0 ? 0.0 : 0.5;
  const QpProblem child = testing::MpcProblem(horizon, smooth, vehicle_rows, 2024);
  QpProblem parent = child;
  if (vehicle_rows > 0) {
    parent.row_lower(child.num_rows() - 1) = -kInfinity;
    parent.row_upper(child.num_rows() - 1) = kInfinity;
  }
  ActiveSetSolver solver;
  const WorkingSet parent_set = solver.Solve(parent).working_set;
  const QpResult& check = solver.Solve(child);
  if (check.status != QpStatus::kOptimal) {
    state.SkipWithError(check.BriefReport().c_str());
    return;
  }
  int active_rows = 0;
  for (int r = horizon; r < child.num_rows(); ++r) active_rows += check.working_set.rows[r] != 0;
  const WorkingSet* warm = mode == 2 ? &parent_set : nullptr;
  double iterations = 0.0, proximal = 0.0;
  std::vector<double> solve_us;
  solve_us.reserve(1 << 16);
  for (auto _ : state) {
    if (mode == 0) solver.InvalidateHessian();
    const auto start = std::chrono::steady_clock::now();
    const QpResult& result = solver.Solve(child, warm);
    benchmark::DoNotOptimize(result.x.data());
    solve_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
    iterations += result.iterations;
    proximal += result.proximal_iterations;
  }
  std::sort(solve_us.begin(), solve_us.end());
  state.counters["p50_us"] = solve_us[solve_us.size() / 2];
  state.counters["p99_us"] = solve_us[std::min(solve_us.size() - 1, solve_us.size() * 99 / 100)];
  state.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  state.counters["proximal"] = benchmark::Counter(proximal, benchmark::Counter::kAvgIterations);
  state.counters["active_rows"] = active_rows;
}

BENCHMARK(BM_MpcQp)
    ->ArgNames({"H", "rows", "mode", "smooth"})
    ->ArgsProduct({{10, 20, 40, 80}, {0, 1, 2, 3, 4, 5, 6}, {0, 1, 2}, {0, 1}})
    ->MinTime(0.05)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace overtake::qp

BENCHMARK_MAIN();
