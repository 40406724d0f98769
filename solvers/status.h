// The one status of a solve (docs/formulation.md, "Results").
#pragma once

#include <optional>
#include <string_view>

namespace overtake::solvers {

enum class Status {
  kOptimal,     // feasible plan within the backend's gap tolerance of the global minimum
  kFeasible,    // feasible plan, optimality not proven (heuristic, or a limit stopped the search)
  kInfeasible,  // proven: no plan satisfies (C1)-(C4)
  kNoSolution,  // a heuristic found no plan; says nothing about feasibility
  kTimeLimit,   // a limit stopped the search before any feasible plan was found
  kError,       // the instance could not be solved (bad data, numerical failure); see message
};

std::string_view ToString(Status status);
std::optional<Status> StatusFromString(std::string_view text);

// True for the statuses that carry a plan (u, lane, objective).
inline bool HasPlan(Status status) { return status == Status::kOptimal || status == Status::kFeasible; }

}  // namespace overtake::solvers
