// Differential fuzzer: a small instance decoded from the bytes (fuzz/small_instance.h) is
// solved by every registered backend (solvers/registry.h), with the exact backends set up
// to be exact (enum: max_switches = H) and time limits far above what H <= 8 needs.
// ipopt-round joins on one input in 8 (by its first byte): under ASan it takes about 200 ms
// per instance here against 3 ms for bnb and nlopt-round and 45 ms for enum, so on every input
// it would cut the executions per second by 4.
// Properties, with z* the exact optimum and tol = 2 (1e-6 + 1e-6 |z*|) (two backends each
// within the default gap 1e-6 abs + 1e-6 rel of the minimum):
//   - no backend returns `error` on a valid instance;
//   - every plan passes CheckFeasibility on (C1)-(C4) and its objective is Objective(plan);
//   - the exact backends agree on the status (optimal / infeasible) and on z* within tol;
//   - no backend returns a plan when an exact backend proved `infeasible`, no plan is
//     better than z* - tol, and every proven bound is <= z* + tol.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "formulation/feasibility.h"
#include "formulation/instance.h"
#include "formulation/instance_io.h"
#include "formulation/plan.h"
#include "fuzz/fuzz_check.h"
#include "fuzz/small_instance.h"
#include "solvers/registry.h"
#include "solvers/status.h"

namespace {

namespace formulation = overtake::formulation;
namespace solvers = overtake::solvers;

// The instance under test, as overtake-miqp/1 text for the failure message (replay it with
// `overtake solve`).
std::string g_instance_json;

void Require(bool holds, const std::string& why) { overtake::fuzz::Require(holds, why + "\ninstance:\n" + g_instance_json); }

constexpr char kTimeLimitMs[] = "20000";  // far above any solve at H <= 8; a hang is libFuzzer's -timeout

struct Result {
  std::string backend;
  bool exact = false;
  solvers::Solution solution;
};

constexpr char kSlowBackend[] = "ipopt-round";

std::vector<Result> SolveWithEveryBackend(const formulation::Instance& instance, bool with_slow) {
  std::vector<Result> results;
  for (const solvers::BackendInfo& info : solvers::ListBackends()) {
    if (info.name == kSlowBackend && !with_slow) continue;
    solvers::SettingValues values = {{"time_limit_ms", kTimeLimitMs}};
    if (info.name == "enum") values["max_switches"] = std::to_string(instance.horizon);
    std::unique_ptr<solvers::Backend> backend = solvers::Create(info.name, values);
    results.push_back({info.name, backend->IsExact(instance), backend->Solve(instance)});
  }
  return results;
}

std::string Describe(const Result& r) { return r.backend + ": " + r.solution.BriefReport() + " " + r.solution.message; }

void CheckPlan(const formulation::Instance& instance, const Result& r) {
  Require(r.solution.status != solvers::Status::kError, "error on a valid instance: " + Describe(r));
  if (!solvers::HasPlan(r.solution.status)) return;
  const formulation::FeasibilityReport report = formulation::CheckFeasibility(instance, r.solution.plan);
  Require(report.feasible, "infeasible plan: " + Describe(r) + ": " + report.BriefReport());
  const double z = formulation::Objective(instance, r.solution.plan);
  Require(std::abs(z - r.solution.objective) <= 1e-9 * (1.0 + std::abs(z)),
          "objective is not the plan's: " + Describe(r) + ", plan's " + std::to_string(z));
}

double Tolerance(double z) { return 2.0 * (1e-6 + 1e-6 * std::abs(z)); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const formulation::Instance instance = overtake::fuzz::DecodeSmallInstance(data, size);
  formulation::ValidateInstance(instance);  // the decoder's contract; a throw is a crash
  g_instance_json = formulation::SerializeInstance(instance);
  const std::vector<Result> results = SolveWithEveryBackend(instance, size > 0 && data[0] % 8 == 0);
  for (const Result& r : results) CheckPlan(instance, r);

  const Result* reference = nullptr;  // the first exact backend
  for (const Result& r : results) {
    if (!r.exact) continue;
    const solvers::Status s = r.solution.status;
    Require(s == solvers::Status::kOptimal || s == solvers::Status::kInfeasible,
            "an exact backend neither optimal nor infeasible: " + Describe(r));
    if (reference == nullptr) {
      reference = &r;
      continue;
    }
    Require(s == reference->solution.status, "exact backends disagree: " + Describe(*reference) + " vs " + Describe(r));
    if (s == solvers::Status::kOptimal) {
      const double z = reference->solution.objective;
      Require(std::abs(r.solution.objective - z) <= Tolerance(z),
              "exact objectives differ: " + Describe(*reference) + " vs " + Describe(r));
    }
  }
  Require(reference != nullptr, "no exact backend");

  const bool infeasible = reference->solution.status == solvers::Status::kInfeasible;
  const double z = reference->solution.objective;
  for (const Result& r : results) {
    if (infeasible) {
      Require(!solvers::HasPlan(r.solution.status),
              "a plan on an instance " + reference->backend + " proved infeasible: " + Describe(r));
      continue;
    }
    if (solvers::HasPlan(r.solution.status)) {
      Require(r.solution.objective >= z - Tolerance(z), "a plan better than the exact optimum: " + Describe(r));
    }
    if (r.solution.bound) {
      Require(*r.solution.bound <= z + Tolerance(z), "a bound above the exact optimum: " + Describe(r));
    }
  }
  return 0;
}
