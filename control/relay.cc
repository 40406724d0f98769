#include "control/relay.h"

#include "control/coverage.h"

#include <algorithm>
#include <utility>

namespace overtake::control {

std::vector<Message> ToRelay(const std::vector<Message>& received, int hops) {
  std::vector<Message> out;
  for (const Message& m : received) {
    if (m.hops >= hops) continue;
    Message copy = m;
    copy.relayed.clear();
    ++copy.hops;
    out.push_back(std::move(copy));
  }
  return out;
}

std::vector<Message> Flatten(const std::vector<Message>& delivered, const std::string& receiver) {
  std::vector<Message> out;
  for (const Message& m : delivered) {
    if (m.sender == receiver) continue;
    Message own = m;
    own.relayed.clear();
    out.push_back(std::move(own));
    for (const Message& r : m.relayed)
      if (r.sender != receiver) out.push_back(r);
  }
  return out;
}

double CavKnownReach(const VehicleState& ego, const std::vector<Message>& delivered, double range, double v_max,
                     double period, double road_length) {
  const Frame frame{ego.dir, road_length};
  const double start = frame.S(ego.x);
  std::vector<std::pair<double, double>> windows{{start - range, start + range}};
  const double half = range - 2 * v_max * period;
  for (const Message& m : delivered)
    if (m.hops == 0 && m.relays_last_period && half > 0)
      windows.emplace_back(frame.S(m.sender_x) - half, frame.S(m.sender_x) + half);
  return ChainReach(std::move(windows), start, road_length);
}

}  // namespace overtake::control
