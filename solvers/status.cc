#include "solvers/status.h"

#include <array>
#include <utility>

namespace overtake::solvers {
namespace {

constexpr std::array<std::pair<Status, std::string_view>, 6> kNames{{
    {Status::kOptimal, "optimal"},
    {Status::kFeasible, "feasible"},
    {Status::kInfeasible, "infeasible"},
    {Status::kNoSolution, "no_solution"},
    {Status::kTimeLimit, "time_limit"},
    {Status::kError, "error"},
}};

}  // namespace

std::string_view ToString(Status status) {
  for (auto [s, name] : kNames)
    if (s == status) return name;
  return "error";
}

std::optional<Status> StatusFromString(std::string_view text) {
  for (auto [s, name] : kNames)
    if (name == text) return s;
  return std::nullopt;
}

}  // namespace overtake::solvers
