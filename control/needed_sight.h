// The sight a pass needs ("Why no pass"): for a CAV in its own lane behind a slower leader, the
// smallest oncoming sight S at which its pass problem (candidate_problems.h) is feasible when
// the unknown part of the oncoming lane begins S ahead and whatever is there comes at
// cav.unseen_speed (the complete-the-pass model: one unseen vehicle at the speed limit, no
// slower-HDV stretch). The known vehicles, the wall at the road end and every other virtual
// obstacle stay as the controller builds them. Feasibility is monotone in S (a farther unseen
// vehicle only loosens (C4)), so S is found by bisection to `resolution` over [0, D], D the
// distance to the road end, where the unseen vehicle is what may enter there.
#pragma once

#include <optional>

#include "control/settings.h"
#include "control/situation.h"
#include "solvers/backend.h"

namespace overtake::control {

// What blocks a pass that no sight would let start: the known oncoming vehicles (it is feasible
// without them), or the own lane (still infeasible without them: the queue to pass, the gaps to
// return into, the horizon, the road end).
enum class PassBlock { kNone, kOncoming, kOwnLane };

struct NeededSight {
  double sight = 0.0;                   // m; the smallest S found feasible (within `resolution`); infinite when blocked
  PassBlock blocked = PassBlock::kNone;
  int solves = 0;                       // backend solves it took
};

// The pass problem of `situation` (candidate_problems.h) with the unknown part of the oncoming
// lane `sight` m ahead and one unseen vehicle there at cav.unseen_speed; nullopt when it has none.
std::optional<formulation::Instance> PassProblemWithSight(Situation situation, double sight,
                                                          const ControlSettings& settings, const CavSettings& cav);

// nullopt when the situation has no pass problem (no slower leader, the ego yields, or it is in
// the oncoming lane). Blocked when the pass problem is infeasible or unsolved even at S = D (a
// backend that proves nothing counts as infeasible); then solved once more without the known
// oncoming vehicles to tell what blocks it.
std::optional<NeededSight> MeasureNeededSight(const Situation& situation, const ControlSettings& settings,
                                              const CavSettings& cav, solvers::Backend& backend,
                                              double resolution = 5.0);

}  // namespace overtake::control
