#include "formulation/feasibility.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace overtake::formulation {
namespace {

// Keeps the worst violation seen so far.
class WorstViolation {
 public:
  void Offer(double amount, const char* constraint, int vehicle, int step) {
    if (amount > report_.worst_violation || (std::isnan(amount) && report_.constraint.empty())) {
      report_.worst_violation = std::isnan(amount) ? INFINITY : amount;
      report_.constraint = constraint;
      report_.vehicle = vehicle;
      report_.step = step;
    }
  }
  FeasibilityReport Finish(const Instance& instance, double tolerance) {
    report_.feasible = report_.worst_violation <= tolerance;
    if (!report_.feasible) {
      std::ostringstream out;
      out << report_.constraint << " violated by " << report_.worst_violation;
      if (report_.step >= 0) out << " at step " << report_.step;
      if (report_.vehicle >= 0) {
        out << " for vehicle " << report_.vehicle;
        const std::string& id = instance.vehicles[report_.vehicle].id;
        if (!id.empty()) out << " (" << id << ")";
      }
      report_.message = out.str();
    }
    return report_;
  }

 private:
  FeasibilityReport report_;
};

}  // namespace

std::string FeasibilityReport::BriefReport() const {
  if (feasible) return "feasible (worst violation " + std::to_string(worst_violation) + ")";
  return "infeasible: " + message;
}

FeasibilityReport CheckFeasibility(const Instance& instance, const Plan& plan, double tolerance) {
  WorstViolation worst;
  const int horizon = instance.horizon;
  if (static_cast<int>(plan.u.size()) != horizon || static_cast<int>(plan.lane.size()) != horizon) {
    worst.Offer(INFINITY, "shape", -1, -1);
    return worst.Finish(instance, tolerance);
  }
  const Limits& lim = instance.limits;
  const std::vector<double> s = EgoPositions(instance, plan.u);
  double previous = instance.ego.v;
  for (int j = 1; j <= horizon; ++j) {
    const double u = plan.u[j - 1];
    const int lane = plan.lane[j - 1];
    if (lane != kOwnLane && lane != kOncomingLane) worst.Offer(INFINITY, "shape", -1, j);
    worst.Offer(std::max(-u, u - lim.v_max), "C1", -1, j);
    const double du = u - previous;
    worst.Offer(std::max(lim.a_min * instance.dt - du, du - lim.a_max * instance.dt), "C2", -1, j);
    previous = u;
    for (int p = 0; p < static_cast<int>(instance.vehicles.size()); ++p) {
      const Vehicle& veh = instance.vehicles[p];
      if (veh.lane != lane) continue;  // (C3) binds when D(j)=0, (C4) when D(j)=1
      double required = instance.Clearance(p, j);
      if (veh.lane == kOncomingLane) required += instance.EgoSpeedFactor() * u;
      worst.Offer(required - std::abs(veh.s[j] - s[j]), veh.lane == kOwnLane ? "C3" : "C4", p, j);
    }
  }
  return worst.Finish(instance, tolerance);
}

}  // namespace overtake::formulation
