#include "control/selection.h"

#include <algorithm>

namespace overtake::control {

std::vector<Selected> SelectVehicles(const Frame& frame, double ego_s, const std::vector<Track>& known,
                                     const SelectionLimits& limits) {
  std::vector<Selected> leaders[2], followers[2];
  for (const Track& t : known) {
    Selected c{t, frame.Lane(t.state), frame.Reference(t.state), 0.0, false};
    c.z = c.s0 - ego_s;
    (c.z >= 0 ? leaders : followers)[c.lane].push_back(c);
  }
  auto by_distance = [](const Selected& a, const Selected& b) {
    const double da = std::abs(a.z), db = std::abs(b.z);
    return da != db ? da < db : a.track.state.id < b.track.state.id;
  };
  std::vector<Selected> out;
  auto take = [&](std::vector<Selected>& v, int n) {
    std::sort(v.begin(), v.end(), by_distance);
    for (int i = 0; i < n && i < static_cast<int>(v.size()); ++i) out.push_back(v[i]);
  };
  take(leaders[0], limits.own_leaders);
  take(followers[0], limits.own_followers);
  take(leaders[1], limits.oncoming_leaders);
  take(followers[1], limits.oncoming_followers);
  return out;
}

}  // namespace overtake::control
