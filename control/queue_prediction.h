// Queue-consistent prediction (control.queue_prediction, beyond the paper): the regression of
// each vehicle alone lets a fast follower drive through the slower vehicle ahead of it in its
// lane (a CAV at 19.6 m/s predicted at constant speed 100 m behind one at 8.7 m/s "arrives"
// beside it at the end of the horizon), so that a pass plans to return into a gap that closes.
#pragma once

#include <vector>

#include "control/selection.h"
#include "formulation/instance.h"

namespace overtake::control {

// For every pair of selected vehicles in one lane of the ego's frame travelling in one
// direction, follower f directly behind leader l (in their direction of travel), with bodies
// [ŝ - L, ŝ] on the ego's axis and σ = +1 for the ego's direction, -1 for the other:
//   σ ŝf(j) <= σ ŝl(j) - g - (σ > 0 ? Ll : Lf)   for j = 1..H,
// and where this moves ŝf(j), v̂f(j) <= v̂l(j) (the follower has closed up and drives at its
// leader's speed). Applied front to back, so a cap carries down the queue. Rows of `instance`
// are those of `selected` (BuildInstance's order); only vehicles predicted by regression
// (not by a shared plan) are moved, and a planned leader caps only at the steps it is in the
// lane. g: the standstill gap every vehicle keeps (SUMO's minGap).
void KeepQueueOrder(const std::vector<Selected>& selected, int ego_dir, double gap, formulation::Instance& instance);

}  // namespace overtake::control
