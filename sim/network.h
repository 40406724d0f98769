// The straight two-lane bidirectional road, built with netconvert at run start.
#pragma once

#include <filesystem>

#include "sim/settings.h"

namespace overtake::sim {

inline constexpr const char* kEdgeForward = "AB";   // A (x = 0) -> B (x = L)
inline constexpr const char* kEdgeBackward = "BA";  // B -> A
inline constexpr const char* kRouteForward = "r_ab";
inline constexpr const char* kRouteBackward = "r_ba";

// Writes road.nod.xml / road.edg.xml into `dir` and runs
//   netconvert --opposites.guess true --no-turnarounds ...
// giving road.net.xml: nodes A (0,0) and B (L,0), edges AB and BA with one lane each
// (width L_w, speed v̄), paired as opposite lanes. Throws std::runtime_error on failure.
std::filesystem::path BuildNetwork(const RoadSettings& road, const std::filesystem::path& dir);

}  // namespace overtake::sim
