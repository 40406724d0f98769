// The scenes of the scaling benchmark (benchmarks/scaling): one seeded random scene per
// (axis, point, seed), built with RandomInstance's kCountedTraffic so that along an axis only
// the swept quantity changes.
//   - kHorizonFixedSeconds: H varies, Ts = T / H with T fixed (the default instance's
//     H Ts = 20 x 0.5 s = 10 s): the same road and motion, finer steps.
//   - kHorizonFixedStep: H varies, Ts fixed (0.5 s): the horizon looks further ahead.
//   - kVehicles: n surrounding vehicles at H = 20, Ts = 0.5 s; one seed's scene with n
//     vehicles is its scene with n + 1 less the last vehicle.
// On the two horizon axes a seed gives the same ego and vehicles at every H (distances are
// drawn for 10 s and scaled by clamp(H Ts / 10 s, 0.25, 1), as in RandomInstance).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "formulation/instance.h"

namespace overtake::test_support {

enum class ScalingAxis {
  kHorizonFixedSeconds,  // H in {10, 20, 40, 80, 160}, Ts = T / H
  kHorizonFixedStep,     // H in {10, 20, 40, 80, 160}, Ts fixed
  kVehicles,             // n in {0, 1, 2, 4, 7, 10, 14} at H = 20
};

struct ScalingSceneOptions {
  double horizon_seconds = 10.0;  // T = H Ts on kHorizonFixedSeconds, s (the default instance's)
  double dt = 0.5;                // Ts on kHorizonFixedStep and kVehicles, s
  int horizon = 20;               // H on kVehicles
  int vehicles = 4;               // n on the two horizon axes
};

// The axis's default points: H for the horizon axes, n for kVehicles.
std::vector<int> DefaultScalingPoints(ScalingAxis axis);

// The scene of `seed` at the point `value` (H or n) of `axis`: kCountedTraffic with the paper's
// weights and limits. Throws std::invalid_argument for H < 1 or n < 0.
formulation::Instance ScalingInstance(ScalingAxis axis, int value, std::uint64_t seed,
                                      const ScalingSceneOptions& options = {});

// "horizon_fixed_seconds", "horizon_fixed_step", "vehicles"; and back (none when unknown).
std::string_view ToString(ScalingAxis axis);
std::optional<ScalingAxis> ScalingAxisFromString(std::string_view name);

// Every axis, in the order above.
std::vector<ScalingAxis> AllScalingAxes();

}  // namespace overtake::test_support
