// The vehicles handed to the MI-MPC (paper eq. fullInformationSet): W_i = I_i ∩ (O_i ∪ C_i).
#pragma once

#include <vector>

#include "control/scene.h"
#include "control/tracks.h"

namespace overtake::control {

struct Selected {
  Track track;
  int lane = 0;     // in the ego's frame: 0 original lane (its direction), 1 oncoming lane
  double s0 = 0.0;  // Frame::Reference of the vehicle, m
  double z = 0.0;   // s0 - s_ego, m
  bool planned = false;  // predicted by its shared plan (plan_prediction.h), not by regression
};

struct SelectionLimits {
  int own_leaders = 3;         // leaders in the original lane
  int own_followers = 1;       // followers in the original lane
  int oncoming_leaders = 2;    // vehicles ahead in the oncoming lane (approaching)
  int oncoming_followers = 1;  // vehicles behind in the oncoming lane (already passed)
};

// I_i from the known vehicles: in each lane of the ego's frame ("original lane" is the
// ego's direction of travel, also while it drives in the oncoming lane) the nearest
// leaders (z >= 0, by increasing z) and followers (z < 0, by decreasing z).
// Order: own leaders, own follower, oncoming leaders, oncoming follower.
std::vector<Selected> SelectVehicles(const Frame& frame, double ego_s, const std::vector<Track>& known,
                                     const SelectionLimits& limits = {});

}  // namespace overtake::control
