#include "solvers/solution.h"

#include <sstream>

#include <nlohmann/json.hpp>

namespace overtake::solvers {

std::string Solution::BriefReport() const {
  std::ostringstream out;
  out << backend << ": " << ToString(status);
  if (HasPlan(status)) out << ", objective " << objective;
  if (bound) out << ", bound " << *bound;
  out << ", " << nodes << " nodes, " << solve_time_ms << " ms";
  if (!message.empty()) out << " (" << message << ")";
  return out.str();
}

nlohmann::json SolutionToJson(const Solution& solution, const std::string& instance) {
  nlohmann::json out = {
      {"format", "overtake-solution/1"},
      {"instance", instance},
      {"backend", solution.backend},
      {"status", ToString(solution.status)},
      {"exact", solution.exact},
  };
  if (HasPlan(solution.status)) {
    out["objective"] = solution.objective;
    out["u"] = solution.plan.u;
    out["lane"] = solution.plan.lane;
  }
  if (solution.bound && std::isfinite(*solution.bound)) out["bound"] = *solution.bound;
  out["nodes"] = solution.nodes;
  out["solve_time_ms"] = solution.solve_time_ms;
  if (!solution.message.empty()) out["message"] = solution.message;
  return out;
}

}  // namespace overtake::solvers
