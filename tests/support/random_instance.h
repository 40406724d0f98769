// Seeded random instances that look like the paper's SUMO road (two lanes, one per
// direction; HDVs at 5-15 m/s, oncoming traffic closing in). Deterministic from the seed
// on every platform (see rng.h).
#pragma once

#include <cstdint>
#include <string_view>

#include "formulation/instance.h"

namespace overtake::test_support {

// What kind of scene to draw.
enum class SceneKind {
  kTraffic,         // realistic traffic; feasible or not, as it falls
  kInfeasible,      // infeasible by construction, checked by InfeasibilityWitness: a third
                    // (by seed) with v0 > v̄ - A_min Ts, the rest a squeezed mid-overtake
  kTwoLeaders,      // hard: two slow leaders with a gap, oncoming traffic timed between them,
                    // designed so that a good plan uses two separate oncoming-lane blocks
  kDenseOncoming,   // hard: a platoon of oncoming vehicles with one short window
  kDensePlatoons,   // dense traffic: max_vehicles (7) vehicles in platoons in both lanes,
                    // stop-and-go speeds, a follower close behind (DensePlatoons)
  kCountedTraffic,  // realistic traffic with exactly max_vehicles vehicles (any number, e.g. 14)
                    // on the stretch the ego reaches, split over both lanes and directions; the
                    // first n vehicles of a seed's scene are its scene with n
};

// How to pick the objective weights (γ1, γ2, γ3).
enum class WeightChoice {
  kPaper,       // 1, 2, 0.5
  kZeroSmooth,  // 1, 2, 0: the objective is linear
  kRandom,      // γ1 in [0.5, 2], γ2 in [0, 5], γ3 in [0, 1]
  kDataSet,     // the data set's mix: 80 % paper, 15 % zero smooth, 5 % random
};

struct RandomInstanceOptions {
  int horizon = 20;          // H; distances scale with H (see below), cross-checks use H <= 10
  double dt = 0.5;           // Ts, s
  int max_vehicles = 7;      // at most this many surrounding vehicles (kTraffic draws 0..max,
                             // kCountedTraffic places exactly this many)
  SceneKind kind = SceneKind::kTraffic;
  WeightChoice weights = WeightChoice::kPaper;
  double ego_oncoming_probability = 0.15;  // kTraffic, kCountedTraffic: chance that the ego is mid-overtake
  // Longitudinal distances are drawn for H Ts = 10 s and multiplied by
  // clamp(H Ts / 10 s, 0.25, 1), so that short horizons still meet their traffic.
  bool scale_distances = true;
};

formulation::Instance RandomInstance(std::uint64_t seed, const RandomInstanceOptions& options = {});

std::string_view ToString(SceneKind kind);

}  // namespace overtake::test_support
