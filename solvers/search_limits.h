// The limits and gap tolerances of an exact tree search, shared by `bnb` and `enum`: one
// declaration, one list of setting fields, one validity check.
#pragma once

#include <string>
#include <vector>

#include "solvers/settings.h"

namespace overtake::solvers {

struct SearchLimits {
  double time_limit_ms = 500.0;  // wall-time limit of one solve, ms (the paper's control period)
  double absolute_gap = 1e-6;    // a node is cut off when bound >= incumbent - max(absolute_gap,
  double relative_gap = 1e-6;    //   relative_gap |incumbent|): `optimal` is within this gap
  int node_limit = 10000000;     // stop after this many search nodes (then `feasible` or `time_limit`)

  // The four fields as settings (time_limit_ms, absolute_gap, relative_gap, node_limit).
  std::vector<SettingField> Fields();
  bool IsValid(std::string* why) const;

  // incumbent - max(absolute_gap, relative_gap |incumbent|): the level at which a node's bound
  // cuts it off, so that the incumbent is within the gap of every plan left unexplored.
  double PruneLevel(double incumbent) const;
};

}  // namespace overtake::solvers
