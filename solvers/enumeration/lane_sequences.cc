#include "solvers/enumeration/lane_sequences.h"

#include <algorithm>
#include <functional>

namespace overtake::solvers::enumeration {

std::vector<std::vector<int>> LaneSequences(int horizon, int start_lane, int max_switches) {
  std::vector<std::vector<int>> out;
  std::vector<int> current(horizon);
  for (int switches = 0; switches <= std::min(max_switches, horizon); ++switches) {
    // Choose the `switches` steps j (1..H) at which D(j) != D(j-1), in increasing order.
    std::function<void(int, int, int)> place = [&](int step, int left, int lane) {
      if (step > horizon) {
        if (left == 0) out.push_back(current);
        return;
      }
      if (horizon - step + 1 < left) return;
      if (left > 0) {  // switch at this step
        current[step - 1] = 1 - lane;
        place(step + 1, left - 1, 1 - lane);
      }
      current[step - 1] = lane;  // stay
      place(step + 1, left, lane);
    };
    place(1, switches, start_lane);
  }
  return out;
}

}  // namespace overtake::solvers::enumeration
