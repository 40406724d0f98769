// A candidate solution (u, D) of an instance, and the ego trajectory it implies.
#pragma once

#include <vector>

#include "formulation/instance.h"

namespace overtake::formulation {

struct Plan {
  std::vector<double> u;  // commanded speeds u(1..H), stored at index j-1
  std::vector<int> lane;  // lane decisions D(1..H), stored at index j-1
};

// Ego positions s(0..H) (index j) from the trapezoid rule
//   s(j) = s(j-1) + Ts (u(j-1) + u(j)) / 2,  u(0) = v0, s(0) = s0.
std::vector<double> EgoPositions(const Instance& instance, const std::vector<double>& u);

// The objective  Σ_{j=1..H} [ -γ1 u(j) + γ2 D(j) + γ3 (u(j) - u(j-1))² ].
double Objective(const Instance& instance, const Plan& plan);

}  // namespace overtake::formulation
