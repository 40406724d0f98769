#include "sim/fault_settings.h"

namespace overtake::sim {

bool FaultSettings::IsValid(std::string* why) const {
  auto probability = [&](double p, const char* key) {
    if (p >= 0 && p <= 1) return true;
    if (why) *why = std::string(key) + ": must be a probability in [0, 1]";
    return false;
  };
  if (!probability(solver_failure, "faults.solver_failure") || !probability(solver_timeout, "faults.solver_timeout") ||
      !probability(vehicle_removal, "faults.vehicle_removal") ||
      !probability(lane_change_drop, "faults.lane_change_drop"))
    return false;
  if (!(removal_range > 0)) {
    if (why) *why = "faults.removal_range: must be > 0 m";
    return false;
  }
  return true;
}

}  // namespace overtake::sim
