// Helpers shared by the backend suites: reference solves and tolerance checks.
#pragma once

#include <cmath>
#include <string>

#include "formulation/instance.h"
#include "solvers/registry.h"

namespace overtake::testing {

// The absolute objective tolerance of docs/formulation.md's default gap (1e-6 + 1e-6 |f|),
// doubled: two exact backends may each be off by one gap in opposite directions.
inline double AgreementTolerance(double objective) { return 2.0 * (1e-6 + 1e-6 * std::abs(objective)); }

// `enum` over every lane sequence, without a time limit: the reference optimum for H <= 10.
inline solvers::Solution ReferenceSolve(const formulation::Instance& instance) {
  auto reference = solvers::Create("enum", {{"max_switches", std::to_string(instance.horizon)},
                                            {"time_limit_ms", "1e9"}});
  return reference->Solve(instance);
}

}  // namespace overtake::testing
