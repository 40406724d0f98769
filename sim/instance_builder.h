// The MI-MPC instance of one CAV at one controller period, in the CAV's own frame.
#pragma once

#include <vector>

#include "formulation/instance.h"
#include "sim/scene.h"
#include "sim/selection.h"
#include "sim/settings.h"

namespace overtake::sim {

inline constexpr const char* kRoadEndId = "road_end";

// Ego: s0 = S(x), v0 = measured speed, l0 = Frame::Lane. Each selected vehicle p gets
// v̂p = PredictSpeeds(memory, v, v̄, H, H_a) and ŝp = PredictPositions(s0, ±1, v̂p, Ts)
// (+1 travelling with the ego, -1 oncoming). With road_end_wall, a standing obstacle fills
// the oncoming lane from the road end on (ŝ = L + 1000, length 1000): the CAV must be back
// in its lane, by the margin M0, before the road ends (beyond the paper).
formulation::Instance BuildInstance(const VehicleState& ego, const Frame& frame, const std::vector<Selected>& selected,
                                    const SimulationSettings& settings);

}  // namespace overtake::sim
