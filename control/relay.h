// Relaying of V2V messages (beyond the paper; cav.relay_hops): a CAV forwards, with its own
// message, the messages it received in the previous period, so that what a CAV knows reaches
// past its own communication range: the chain of covers (coverage.h) goes on, and the stretch
// in which every CAV is known (perception.h, fast sight) grows by the relayers' ranges.
#pragma once

#include <string>
#include <vector>

#include "control/scene.h"
#include "control/v2v.h"

namespace overtake::control {

// The messages a CAV forwards: those of `received` (direct and relayed, flattened) that have
// travelled fewer than `hops` hops, each one hop further, without nested relays.
std::vector<Message> ToRelay(const std::vector<Message>& received, int hops);

// The delivered messages and the ones they relay, in one list; none sent by `receiver`. A
// sender may appear several times with different ages (MergeKnown keeps the newest track).
std::vector<Message> Flatten(const std::vector<Message>& delivered, const std::string& receiver);

// The stretch ahead of `ego` (m from its front, along its direction) in which every CAV on the
// road is known to it on perfect links (no loss, no delay). Every CAV broadcasts its own state
// each period, so every CAV within `range` of the ego is known. A direct sender r that relays
// the previous period (relays_last_period) forwards every CAV that was within `range` of it a
// period ago, and since then every CAV moved at most v̄ Ts and r too: every CAV within
// range - 2 v̄ Ts of r is known. The windows chain from the ego's own; capped at the road end,
// where CAVs enter unknown.
double CavKnownReach(const VehicleState& ego, const std::vector<Message>& delivered, double range, double v_max,
                     double period, double road_length);

}  // namespace overtake::control
