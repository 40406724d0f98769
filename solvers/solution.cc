#include "solvers/solution.h"

#include <cmath>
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

nlohmann::json SearchStatsToJson(const SearchStats& stats) {
  nlohmann::json out = {
      {"nodes_explored", stats.nodes_explored},
      {"qps_solved", stats.qps_solved},
      {"nodes_inherited", stats.nodes_inherited},
      {"qp_iterations", stats.qp_iterations},
  };
  if (stats.root_bound && std::isfinite(*stats.root_bound)) out["root_bound"] = *stats.root_bound;
  if (stats.first_incumbent_ms) out["first_incumbent_ms"] = *stats.first_incumbent_ms;
  if (stats.rounding) {
    const RoundingTrail& trail = *stats.rounding;
    nlohmann::json rounding = {{"repairs_tried", trail.repairs_tried}};
    if (!trail.plan_step.empty()) {
      rounding["plan_step"] = trail.plan_step;
      if (trail.threshold && std::isfinite(*trail.threshold)) rounding["threshold"] = *trail.threshold;
      rounding["consistent_sides"] = trail.consistent_sides;
      if (trail.plan_step == "R3") rounding["return_step"] = trail.return_step;
    }
    out["rounding"] = std::move(rounding);
  }
  return out;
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
  out["cpu_time_ms"] = solution.cpu_time_ms;
  out["stats"] = SearchStatsToJson(solution.stats);
  if (!solution.message.empty()) out["message"] = solution.message;
  return out;
}

}  // namespace overtake::solvers
