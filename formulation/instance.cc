#include "formulation/instance.h"

#include <cmath>

namespace overtake::formulation {

double Instance::DataMargin(int p, int j) const {
  const Vehicle& veh = vehicles[p];
  const double v = veh.v[j];
  double m = margins.nominal + margins.velocity / limits.v_max * v +
             margins.accel / limits.a_max * std::abs(v - veh.v[j - 1]) / dt;
  if (veh.lane == kOncomingLane) m += margins.lane / limits.v_max * v;
  return m;
}

}  // namespace overtake::formulation
