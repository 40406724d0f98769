#include "control/situation.h"

namespace overtake::control {

const Selected* OwnLaneLeader(const Situation& s) {
  const Selected* leader = nullptr;
  for (const Selected& c : s.selected)
    if (c.lane == formulation::kOwnLane && c.z >= 0 && c.track.state.dir == s.ego.dir && (!leader || c.z < leader->z))
      leader = &c;
  return leader;
}

}  // namespace overtake::control
