#include "control/safe_distance.h"

#include <algorithm>
#include <cmath>

namespace overtake::control {

double MaxSafeSpeed(double gap, double v0, double v_leader, double period, const SafetyModel& m) {
  const double c = gap + v_leader * v_leader / (2 * m.leader_brake) - period * v0 / 2 - m.min_gap;
  if (c < 0) return 0.0;
  const double b = m.ego_brake;
  return b * (-period / 2 + std::sqrt(period * period / 4 + 2 * c / b));
}

double FollowerComfortGap(double v_follower, double v_leader, const SafetyModel& m) {
  const double tb = m.follower_tau * m.follower_decel;
  const double reach = std::max(0.0, v_follower - m.follower_decel * m.sim_step) + tb;
  const double g = (reach * reach - tb * tb - v_leader * v_leader * m.follower_decel / m.ego_brake) /
                   (2 * m.follower_decel);
  return std::max(0.0, g) + m.min_gap;
}

}  // namespace overtake::control
