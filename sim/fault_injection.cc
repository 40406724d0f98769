#include "sim/fault_injection.h"

#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

namespace overtake::sim {

nlohmann::json FaultCountsJson(const FaultCounts& c) {
  return {{"solver_failures", c.solver_failures},
          {"solver_timeouts", c.solver_timeouts},
          {"vehicles_removed", c.vehicles_removed},
          {"lane_changes_dropped", c.lane_changes_dropped}};
}

bool FaultInjector::Draw(double probability) {
  return probability > 0 && std::bernoulli_distribution(probability)(rng_);
}

SolverFault FaultInjector::DrawSolverFault() {
  if (Draw(settings_.solver_failure)) {
    ++counts_.solver_failures;
    return SolverFault::kFailure;
  }
  if (Draw(settings_.solver_timeout)) {
    ++counts_.solver_timeouts;
    return SolverFault::kTimeout;
  }
  return SolverFault::kNone;
}

bool FaultInjector::DropLaneChange() {
  if (!Draw(settings_.lane_change_drop)) return false;
  ++counts_.lane_changes_dropped;
  return true;
}

std::optional<std::string> FaultInjector::DrawRemoval(const control::Scene& scene) {
  if (!Draw(settings_.vehicle_removal)) return std::nullopt;
  std::vector<const control::VehicleState*> cavs;
  for (const control::VehicleState& v : scene)
    if (v.cav) cavs.push_back(&v);
  if (cavs.empty()) return std::nullopt;
  const control::VehicleState& cav = *cavs[std::uniform_int_distribution<std::size_t>(0, cavs.size() - 1)(rng_)];
  std::vector<const control::VehicleState*> near;
  for (const control::VehicleState& v : scene)
    if (v.id != cav.id && std::fabs(v.x - cav.x) <= settings_.removal_range) near.push_back(&v);
  if (near.empty()) return std::nullopt;
  ++counts_.vehicles_removed;
  return near[std::uniform_int_distribution<std::size_t>(0, near.size() - 1)(rng_)]->id;
}

}  // namespace overtake::sim
