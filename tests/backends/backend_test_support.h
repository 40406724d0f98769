// Helpers shared by the backend suites: reference solves and tolerance checks.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/instance_io.h"
#include "solvers/registry.h"

namespace overtake::testing {

// The absolute objective tolerance of docs/formulation.md's default gap (1e-6 + 1e-6 |f|),
// doubled: two exact backends may each be off by one gap in opposite directions.
inline double AgreementTolerance(double objective) { return 2.0 * (1e-6 + 1e-6 * std::abs(objective)); }

// `enum` over lane sequences with at most `max_switches` switches, without a time limit. Its
// gap tolerances are docs/formulation.md's, written here rather than taken from the defaults
// that `bnb` shares (solvers/search_limits.h), so that a wrong default cannot reach a reference.
inline std::unique_ptr<solvers::Backend> ReferenceEnumeration(int max_switches) {
  return solvers::Create("enum", {{"max_switches", std::to_string(max_switches)},
                                  {"time_limit_ms", "1e9"},
                                  {"absolute_gap", "1e-6"},
                                  {"relative_gap", "1e-6"}});
}

// `enum` over every lane sequence: the reference optimum for H <= 12.
inline solvers::Solution ReferenceSolve(const formulation::Instance& instance) {
  return ReferenceEnumeration(instance.horizon)->Solve(instance);
}

// Every .json instance of `dir`, in file-name order.
inline std::vector<formulation::Instance> ReadInstanceDirectory(const std::string& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::vector<formulation::Instance> out;
  for (const auto& f : files) out.push_back(formulation::ReadInstanceFile(f));
  return out;
}

}  // namespace overtake::testing
