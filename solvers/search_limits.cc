#include "solvers/search_limits.h"

#include <algorithm>
#include <cmath>

namespace overtake::solvers {

std::vector<SettingField> SearchLimits::Fields() {
  return {
      {"time_limit_ms", "wall-time limit of one solve, ms", &time_limit_ms},
      {"absolute_gap", "absolute optimality gap tolerance", &absolute_gap},
      {"relative_gap", "relative optimality gap tolerance", &relative_gap},
      {"node_limit", "maximum number of search nodes", &node_limit},
  };
}

bool SearchLimits::IsValid(std::string* why) const {
  if (!(time_limit_ms > 0)) return RejectSetting(why, "time_limit_ms", "a number > 0", time_limit_ms);
  if (!(absolute_gap >= 0)) return RejectSetting(why, "absolute_gap", "a number >= 0", absolute_gap);
  if (!(relative_gap >= 0)) return RejectSetting(why, "relative_gap", "a number >= 0", relative_gap);
  if (node_limit < 1) return RejectSetting(why, "node_limit", "an integer >= 1", node_limit);
  return true;
}

double SearchLimits::PruneLevel(double incumbent) const {
  return incumbent - std::max(absolute_gap, relative_gap * std::abs(incumbent));
}

}  // namespace overtake::solvers
