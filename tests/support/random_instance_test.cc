#include "tests/support/random_instance.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "formulation/instance_io.h"
#include "tests/support/infeasibility.h"

namespace overtake::test_support {
namespace {

using formulation::kOncomingLane;

const SceneKind kKinds[] = {SceneKind::kTraffic, SceneKind::kInfeasible, SceneKind::kTwoLeaders,
                            SceneKind::kDenseOncoming, SceneKind::kCountedTraffic};

TEST(RandomInstanceTest, SameSeedSameInstance) {
  for (SceneKind kind : kKinds) {
    const RandomInstanceOptions options{.kind = kind, .weights = WeightChoice::kDataSet};
    EXPECT_EQ(formulation::SerializeInstance(RandomInstance(7, options)),
              formulation::SerializeInstance(RandomInstance(7, options)));
  }
  EXPECT_NE(formulation::SerializeInstance(RandomInstance(7)), formulation::SerializeInstance(RandomInstance(8)));
}

TEST(RandomInstanceTest, EveryKindAndHorizonIsValidAndTrafficLike) {
  for (SceneKind kind : kKinds) {
    for (int horizon : {1, 5, 10, 20}) {
      for (std::uint64_t seed = 0; seed < 40; ++seed) {
        const RandomInstanceOptions options{.horizon = horizon, .kind = kind, .weights = WeightChoice::kRandom};
        const formulation::Instance in = RandomInstance(seed, options);
        SCOPED_TRACE(std::string(ToString(kind)) + " H=" + std::to_string(horizon) + " seed=" + std::to_string(seed));
        EXPECT_NO_THROW(formulation::ValidateInstance(in));
        EXPECT_EQ(in.horizon, horizon);
        EXPECT_LE(in.vehicles.size(), 7u);
        std::set<std::string> ids;
        for (const formulation::Vehicle& veh : in.vehicles) {
          EXPECT_TRUE(ids.insert(veh.id).second) << "duplicate id " << veh.id;
          EXPECT_EQ(veh.id.rfind(veh.lane == kOncomingLane ? "onc." : "own.", 0), 0u) << veh.id;
          for (int j = 0; j < horizon; ++j) {
            // ŝ(j+1) = ŝ(j) ± Ts (v̂(j) + v̂(j+1)) / 2 up to the millimetre rounding of the data.
            const double step = in.dt * (veh.v[j] + veh.v[j + 1]) / 2.0;
            const double expected = veh.s[j] + (veh.lane == kOncomingLane ? -step : step);
            EXPECT_NEAR(veh.s[j + 1], expected, 2e-3) << veh.id << " j=" << j;
            EXPECT_LE(veh.v[j + 1], 20.0);
          }
        }
        if (kind == SceneKind::kInfeasible) {
          EXPECT_GE(InfeasibilityWitness(in), 0);
        }
      }
    }
  }
}

TEST(RandomInstanceTest, WeightChoices) {
  EXPECT_EQ(RandomInstance(3, {.weights = WeightChoice::kZeroSmooth}).weights.smooth, 0.0);
  const formulation::Weights paper = RandomInstance(3, {.weights = WeightChoice::kPaper}).weights;
  EXPECT_EQ(paper.speed, 1.0);
  EXPECT_EQ(paper.lane, 2.0);
  EXPECT_EQ(paper.smooth, 0.5);
}

TEST(RandomInstanceTest, CountedTrafficPlacesExactlyMaxVehicles) {
  for (int count : {0, 1, 5, 14, 30}) {
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      const formulation::Instance in = RandomInstance(seed, {.max_vehicles = count, .kind = SceneKind::kCountedTraffic});
      EXPECT_NO_THROW(formulation::ValidateInstance(in));
      EXPECT_EQ(static_cast<int>(in.vehicles.size()), count);
    }
  }
}

TEST(RandomInstanceTest, MaxVehiclesIsRespected) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    EXPECT_LE(RandomInstance(seed, {.max_vehicles = 2}).vehicles.size(), 2u);
    EXPECT_TRUE(RandomInstance(seed, {.max_vehicles = 0}).vehicles.empty());
    EXPECT_GE(InfeasibilityWitness(RandomInstance(seed, {.max_vehicles = 0, .kind = SceneKind::kInfeasible})), 0);
  }
}

}  // namespace
}  // namespace overtake::test_support
