// Decodes fuzz bytes into a small valid overtaking instance (H <= 8, <= 4 vehicles), for the
// differential fuzzer. Every byte string decodes (missing bytes read as zeros), and every
// decoded instance passes ValidateInstance: the fuzzer explores the problem, not the reader.
#pragma once

#include <cstddef>
#include <cstdint>

#include "formulation/instance.h"

namespace overtake::fuzz {

inline constexpr int kMaxSmallHorizon = 8;
inline constexpr int kMaxSmallVehicles = 4;

// Ranges (paper values inside each): H in 1..8, Ts in [0.2, 1] s, v̄ in [5, 30] m/s,
// A_max in [1, 6], A_min in [-10, -1] m/s², weights 0 or in [1e-3, 3], margins in [0, 15] m,
// ego at s = 0 with v0 in [0, 1.2 v̄], vehicles at ŝ(0) in [-150, 300] m moving along
// their own direction (oncoming: towards the ego) at v̂ >= 0 with a constant acceleration
// in [-3, 3] m/s² (speed clamped at 0), positions by the trapezoid rule.
formulation::Instance DecodeSmallInstance(const std::uint8_t* data, std::size_t size);

}  // namespace overtake::fuzz
