#include "tests/support/scaling_scenes.h"

#include <cmath>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "formulation/instance_io.h"

namespace overtake::test_support {
namespace {

using formulation::Instance;
using formulation::kOncomingLane;
using formulation::kOwnLane;

constexpr int kSeeds = 20;

TEST(ScalingScenesTest, EveryPointGivesValidInstancesWithItsHorizonStepAndCount) {
  for (ScalingAxis axis : AllScalingAxes()) {
    for (int value : DefaultScalingPoints(axis)) {
      for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
        const Instance in = ScalingInstance(axis, value, seed);
        SCOPED_TRACE(std::string(ToString(axis)) + " " + std::to_string(value) + " seed " + std::to_string(seed));
        EXPECT_NO_THROW(formulation::ValidateInstance(in));
        switch (axis) {
          case ScalingAxis::kHorizonFixedSeconds:
            EXPECT_EQ(in.horizon, value);
            EXPECT_NEAR(in.horizon * in.dt, 10.0, 1e-12);
            EXPECT_EQ(in.vehicles.size(), 4u);
            break;
          case ScalingAxis::kHorizonFixedStep:
            EXPECT_EQ(in.horizon, value);
            EXPECT_EQ(in.dt, 0.5);
            EXPECT_EQ(in.vehicles.size(), 4u);
            break;
          case ScalingAxis::kVehicles:
            EXPECT_EQ(in.horizon, 20);
            EXPECT_EQ(in.dt, 0.5);
            EXPECT_EQ(static_cast<int>(in.vehicles.size()), value);
            break;
        }
        std::set<std::string> ids;
        for (const formulation::Vehicle& veh : in.vehicles) EXPECT_TRUE(ids.insert(veh.id).second) << veh.id;
      }
    }
  }
}

TEST(ScalingScenesTest, OptionsSetTheFixedQuantities) {
  const ScalingSceneOptions options{.horizon_seconds = 8.0, .dt = 0.25, .horizon = 12, .vehicles = 3};
  const Instance seconds = ScalingInstance(ScalingAxis::kHorizonFixedSeconds, 32, 1, options);
  EXPECT_EQ(seconds.horizon, 32);
  EXPECT_DOUBLE_EQ(seconds.dt, 0.25);
  EXPECT_EQ(seconds.vehicles.size(), 3u);
  const Instance step = ScalingInstance(ScalingAxis::kHorizonFixedStep, 7, 1, options);
  EXPECT_EQ(step.horizon, 7);
  EXPECT_EQ(step.dt, 0.25);
  const Instance vehicles = ScalingInstance(ScalingAxis::kVehicles, 9, 1, options);
  EXPECT_EQ(vehicles.horizon, 12);
  EXPECT_EQ(vehicles.vehicles.size(), 9u);
  EXPECT_THROW(ScalingInstance(ScalingAxis::kHorizonFixedStep, 0, 1), std::invalid_argument);
  EXPECT_THROW(ScalingInstance(ScalingAxis::kVehicles, -1, 1), std::invalid_argument);
}

TEST(ScalingScenesTest, DeterministicFromTheSeed) {
  for (ScalingAxis axis : AllScalingAxes()) {
    const int value = DefaultScalingPoints(axis).back();
    EXPECT_EQ(formulation::SerializeInstance(ScalingInstance(axis, value, 5)),
              formulation::SerializeInstance(ScalingInstance(axis, value, 5)));
    EXPECT_NE(formulation::SerializeInstance(ScalingInstance(axis, value, 5)),
              formulation::SerializeInstance(ScalingInstance(axis, value, 6)));
  }
}

// Along a horizon axis a seed keeps its scene: the ego and every vehicle's start and speed.
TEST(ScalingScenesTest, HorizonAxesChangeOnlyTheDiscretization) {
  for (ScalingAxis axis : {ScalingAxis::kHorizonFixedSeconds, ScalingAxis::kHorizonFixedStep}) {
    for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
      const Instance base = ScalingInstance(axis, 20, seed);
      for (int horizon : DefaultScalingPoints(axis)) {
        const Instance in = ScalingInstance(axis, horizon, seed);
        SCOPED_TRACE(std::string(ToString(axis)) + " H=" + std::to_string(horizon) + " seed " + std::to_string(seed));
        EXPECT_EQ(in.ego.s, base.ego.s);
        EXPECT_EQ(in.ego.v, base.ego.v);
        EXPECT_EQ(in.ego.lane, base.ego.lane);
        ASSERT_EQ(in.vehicles.size(), base.vehicles.size());
        for (std::size_t p = 0; p < in.vehicles.size(); ++p) {
          EXPECT_EQ(in.vehicles[p].id, base.vehicles[p].id);
          EXPECT_EQ(in.vehicles[p].v.front(), base.vehicles[p].v.front());
          // Distances scale with min(H Ts, 10 s) / 10 s: equal wherever H Ts >= 10 s.
          if (in.horizon * in.dt >= 10.0 - 1e-9) {
            EXPECT_EQ(in.vehicles[p].s.front(), base.vehicles[p].s.front());
          }
        }
      }
      // With T fixed, each vehicle's predicted position at the horizon's end is the same motion.
      if (axis == ScalingAxis::kHorizonFixedSeconds) {
        const Instance fine = ScalingInstance(axis, 160, seed);
        for (std::size_t p = 0; p < fine.vehicles.size(); ++p)
          EXPECT_NEAR(fine.vehicles[p].s.back(), base.vehicles[p].s.back(), 1.0) << fine.vehicles[p].id;
      }
    }
  }
}

// The scene with n vehicles is the first n vehicles of the scene with 14.
TEST(ScalingScenesTest, VehicleAxisScenesAreNested) {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const Instance full = ScalingInstance(ScalingAxis::kVehicles, 14, seed);
    for (int n : DefaultScalingPoints(ScalingAxis::kVehicles)) {
      const Instance in = ScalingInstance(ScalingAxis::kVehicles, n, seed);
      EXPECT_EQ(in.ego.lane, full.ego.lane);
      for (int p = 0; p < n; ++p) {
        SCOPED_TRACE("seed " + std::to_string(seed) + " n " + std::to_string(n) + " vehicle " + std::to_string(p));
        EXPECT_EQ(in.vehicles[p].id, full.vehicles[p].id);
        EXPECT_EQ(in.vehicles[p].lane, full.vehicles[p].lane);
        EXPECT_EQ(in.vehicles[p].length, full.vehicles[p].length);
        EXPECT_EQ(in.vehicles[p].s, full.vehicles[p].s);
        EXPECT_EQ(in.vehicles[p].v, full.vehicles[p].v);
      }
    }
  }
}

// At n = 14 the vehicles are spread over both lanes and both directions, own-lane leaders ahead
// and oncoming vehicles closing in making up most of them, all on the stretch within 600 m of
// the ego and at least 15 m from the vehicles of their lane.
TEST(ScalingScenesTest, VehiclesAreSplitOverLanesAndDirections) {
  int own_ahead = 0, own_behind = 0, oncoming_ahead = 0, oncoming_behind = 0, total = 0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const Instance in = ScalingInstance(ScalingAxis::kVehicles, 14, seed);
    for (std::size_t p = 0; p < in.vehicles.size(); ++p) {
      const formulation::Vehicle& veh = in.vehicles[p];
      EXPECT_LE(std::abs(veh.s.front() - in.ego.s), 600.0) << veh.id;
      for (std::size_t q = 0; q < p; ++q) {
        if (in.vehicles[q].lane == veh.lane) {
          EXPECT_GE(std::abs(in.vehicles[q].s.front() - veh.s.front()), 15.0 - 2e-3) << veh.id << " seed " << seed;
        }
      }
      const bool ahead = veh.s.front() > in.ego.s;
      if (veh.lane == kOwnLane) (ahead ? own_ahead : own_behind) += 1;
      if (veh.lane == kOncomingLane) (ahead ? oncoming_ahead : oncoming_behind) += 1;
      ++total;
      if (veh.lane == kOncomingLane && ahead) {
        EXPECT_LT(veh.s.back(), veh.s.front()) << veh.id;
      }
    }
  }
  EXPECT_EQ(total, 14 * kSeeds);
  EXPECT_GT(own_ahead, total / 4);
  EXPECT_GT(oncoming_ahead, total / 4);
  EXPECT_GT(own_behind, total / 20);
  EXPECT_GT(oncoming_behind, total / 40);
}

TEST(ScalingScenesTest, AxisNamesRoundTrip) {
  for (ScalingAxis axis : AllScalingAxes()) EXPECT_EQ(ScalingAxisFromString(ToString(axis)), axis);
  EXPECT_FALSE(ScalingAxisFromString("horizon").has_value());
}

}  // namespace
}  // namespace overtake::test_support
