// Lane sequences D(1..H) in {0,1}^H with at most `max_switches` lane switches, counting
// D(0) = l0 -> D(1) as a switch. With max_switches >= H every sequence is listed.
#pragma once

#include <vector>

namespace overtake::solvers::enumeration {

// All such sequences, fewest switches first, then by the step of the first switch.
std::vector<std::vector<int>> LaneSequences(int horizon, int start_lane, int max_switches);

}  // namespace overtake::solvers::enumeration
