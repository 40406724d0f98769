// The colours of vehicles in sumo-gui (`overtake simulate --gui`): CAVs by the state of their
// last decision, from the colour-blind-safe palette of Okabe and Ito (2008), which stays
// distinguishable under protanopia, deuteranopia and tritanopia (by lightness as well as hue);
// HDVs in a neutral grey.
#pragma once

#include <array>

#include "sim/sumo_world.h"

namespace overtake::sim {

struct Rgb {
  int r = 0, g = 0, b = 0;
};

inline constexpr Rgb kHdvColour{170, 170, 170};  // grey
// The colour of a CAV in `state`.
inline constexpr Rgb CavColour(CavShown state) {
  switch (state) {
    case CavShown::kOwnLane: return {86, 180, 233};     // Okabe-Ito sky blue
    case CavShown::kOncomingLane: return {230, 159, 0};  // Okabe-Ito orange
    case CavShown::kFallback: return {213, 94, 0};       // Okabe-Ito vermillion
  }
  return {};
}

}  // namespace overtake::sim
