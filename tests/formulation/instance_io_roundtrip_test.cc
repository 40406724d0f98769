// Write -> read gives back the same instance, bit for bit.
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>

#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "formulation/instance_io.h"
#include "tests/support/random_instance.h"
#include "tests/support/scenes.h"

namespace overtake::formulation {
namespace {

// Every number of an instance, in a fixed order.
std::vector<double> Numbers(const Instance& in) {
  std::vector<double> out{static_cast<double>(in.horizon), in.dt, in.limits.v_max, in.limits.a_max,
                          in.limits.a_min, in.weights.speed, in.weights.lane, in.weights.smooth,
                          in.margins.nominal, in.margins.velocity, in.margins.accel, in.margins.lane,
                          in.ego.s, in.ego.v, static_cast<double>(in.ego.lane), in.ego.length};
  for (const Vehicle& veh : in.vehicles) {
    out.push_back(veh.lane);
    out.push_back(veh.length);
    out.insert(out.end(), veh.s.begin(), veh.s.end());
    out.insert(out.end(), veh.v.begin(), veh.v.end());
  }
  return out;
}

void ExpectBitIdentical(const Instance& a, const Instance& b) {
  const std::vector<double> x = Numbers(a), y = Numbers(b);
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(x[i]), std::bit_cast<std::uint64_t>(y[i]))
        << "number " << i << ": " << x[i] << " vs " << y[i];
  ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
  for (std::size_t p = 0; p < a.vehicles.size(); ++p) EXPECT_EQ(a.vehicles[p].id, b.vehicles[p].id);
}

// Values whose decimal form is awkward: not representable (0.1), tiny, subnormal,
// negative zero, 17 significant digits, huge.
Instance AwkwardInstance() {
  Instance in = test_support::LeaderAndOncoming(3);
  in.dt = 0.1;
  in.weights = {1.0 / 3.0, 1e-300, -0.0};
  in.margins.velocity = std::numeric_limits<double>::denorm_min();
  in.margins.accel = 0.30000000000000004;
  in.ego.s = -0.0;
  in.ego.v = 19.999999999999996;
  in.vehicles[0].s = {1e300, -1e-300, 123456789.12345679, 2.0 / 3.0};
  in.vehicles[0].v = {0.1, 0.2, 0.30000000000000004, std::numeric_limits<double>::min()};
  in.vehicles[1].id = "onc.\"quoted\" ü";
  return in;
}

TEST(InstanceRoundTripTest, AwkwardDoublesSurviveBitExact) {
  const Instance in = AwkwardInstance();
  ValidateInstance(in);
  const Instance back = ParseInstance(SerializeInstance(in));
  ExpectBitIdentical(in, back);
  EXPECT_TRUE(std::signbit(back.ego.s));
  EXPECT_TRUE(std::signbit(back.weights.smooth));
}

TEST(InstanceRoundTripTest, RandomInstancesSurvive) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Instance in = test_support::RandomInstance(seed, {.weights = test_support::WeightChoice::kRandom});
    ExpectBitIdentical(in, ParseInstance(SerializeInstance(in)));
  }
}

TEST(InstanceRoundTripTest, ThroughAFile) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("overtake-roundtrip-" + std::to_string(::getpid()) + ".json");
  const Instance in = AwkwardInstance();
  std::ofstream(path) << SerializeInstance(in);
  ExpectBitIdentical(in, ReadInstanceFile(path));
  std::filesystem::remove(path);
}

TEST(InstanceRoundTripTest, EmptyVehicleListAndUnknownFields) {
  nlohmann::json json = InstanceToJson(test_support::EmptyRoad(2));
  ASSERT_TRUE(json["vehicles"].is_array());
  json["scene"] = "anything";            // unknown fields are ignored
  json["ego"]["colour"] = "red";
  const Instance back = InstanceFromJson(json);
  EXPECT_TRUE(back.vehicles.empty());
  EXPECT_EQ(back.horizon, 2);
}

TEST(InstanceRoundTripTest, MissingIdIsEmptyAndIntegerIdIsText) {
  nlohmann::json json = InstanceToJson(test_support::LeaderAndOncoming(2));
  json["vehicles"][0].erase("id");
  json["vehicles"][1]["id"] = 17;
  const Instance back = InstanceFromJson(json);
  EXPECT_EQ(back.vehicles[0].id, "");
  EXPECT_EQ(back.vehicles[1].id, "17");
}

}  // namespace
}  // namespace overtake::formulation
