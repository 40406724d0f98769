// What the controller knows of one CAV at one period: its measured state, the vehicles
// selected around it (their current tracks) and the MI-MPC instance built from them.
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "control/plan_prediction.h"
#include "control/scene.h"
#include "control/selection.h"
#include "formulation/instance.h"

namespace overtake::control {

struct Situation {
  VehicleState ego;
  Frame frame;
  std::vector<Selected> selected;  // in the order of instance.vehicles (the first selected.size() of them)
  formulation::Instance instance;
  // How far ahead the oncoming lane is known to be free of unseen vehicles (coverage.h), m.
  double oncoming_sight = std::numeric_limits<double>::infinity();
  // How far ahead it is known to be free of unseen vehicles faster than cav.unseen_hdv_speed (CAVs), m.
  double fast_sight = std::numeric_limits<double>::infinity();
  // The front-to-front distance to the own-lane leader at which the ego's own sensor sees the
  // other lane to its range: L_v = z L_w / L_c = L_s at z = L_s L_c / L_w (sensing.h), m.
  double full_view_gap = 0.0;
  // How far ahead its own lane is known (cav.known_return_gap), m.
  double own_lane_sight = std::numeric_limits<double>::infinity();
  // v2v.share_plans: the plans received (shifted to now) and the right-of-way claim of the
  // ego's own last plan (plan_prediction.h, HasRightOfWay).
  PlanMap plans;
  double own_claim = kNoClaim;
};

// The nearest vehicle ahead of the ego in its own lane that travels in its direction (the one
// an overtake passes first), or nullptr.
const Selected* OwnLaneLeader(const Situation& situation);

// How many of situation.selected have a row in `instance` (the situation's instance, or one
// built from it): rows p below this are selected[p]'s; virtual obstacles come after them.
inline int SelectedRows(const Situation& situation, const formulation::Instance& instance) {
  return static_cast<int>(std::min(situation.selected.size(), instance.vehicles.size()));
}

}  // namespace overtake::control
