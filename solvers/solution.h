// What a backend returns (format overtake-solution/1).
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "formulation/plan.h"
#include "solvers/status.h"

namespace overtake::solvers {

struct Solution {
  Status status = Status::kError;
  std::string message = "Solve was not called";
  std::string backend;
  bool exact = false;           // the backend's search covers the whole problem
  double objective = NAN;       // objective of `plan` when HasPlan(status)
  std::optional<double> bound;  // proven lower bound on the global minimum, when known
  formulation::Plan plan;       // u(1..H), lane(1..H) when HasPlan(status)
  std::int64_t nodes = 0;       // search nodes (or QPs) the backend processed
  double solve_time_ms = 0.0;   // wall time of the solve alone, in process

  // One line: backend, status, objective, bound, nodes, time.
  std::string BriefReport() const;
};

// The overtake-solution/1 object; `instance` names the instance (path or name).
nlohmann::json SolutionToJson(const Solution& solution, const std::string& instance);

}  // namespace overtake::solvers
