// Events, collisions, metrics and demand on hand-made scenes (the output files: tests/io).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "sim/collisions.h"
#include "sim/demand.h"
#include "sim/events.h"
#include "sim/metrics.h"
#include "tests/control/scene_builders.h"

namespace overtake::sim {
namespace {

using control::kBackward;
using control::kForward;
using control::Scene;
using control::testing::Veh;
constexpr double kL = 2000.0;

Scene Road(double cav_x, bool cav_opposite, double hdv_x) {
  return {Veh("cav", kForward, cav_x, 18, cav_opposite, true), Veh("hdv", kForward, hdv_x, 8),
          Veh("onc", kBackward, 900, 10)};
}

TEST(Events, SuccessWhenAheadOfAVehicleItWasBehind) {
  EventDetector ev(kL);
  ev.Update(0.1, Road(100, false, 120));
  ev.Update(0.2, Road(102, true, 121));
  ev.Update(0.3, Road(140, true, 125));
  ev.Update(0.4, Road(150, false, 126));
  ASSERT_EQ(ev.attempts().size(), 1u);
  const Attempt& a = ev.attempts()[0];
  EXPECT_TRUE(a.success);
  EXPECT_EQ(a.outcome, "success");
  EXPECT_DOUBLE_EQ(a.start, 0.2);
  EXPECT_DOUBLE_EQ(a.end, 0.4);
  EXPECT_EQ(a.passed, 1);
  EXPECT_NEAR(a.min_gap_oncoming, 900 - 140, 1e-9);
}

TEST(Events, FailedWhenReturningBehindAndOpenAtTheEnd) {
  EventDetector ev(kL);
  ev.Update(0.1, Road(100, true, 120));
  ev.Update(0.2, Road(105, false, 121));  // returned, still behind
  ev.Update(0.3, Road(106, true, 122));
  ev.Finish(0.4);
  ASSERT_EQ(ev.attempts().size(), 2u);
  EXPECT_EQ(ev.attempts()[0].outcome, "failed");
  EXPECT_FALSE(ev.attempts()[0].success);
  EXPECT_EQ(ev.attempts()[1].outcome, "unfinished");
  EXPECT_EQ(ev.TakeClosed().size(), 2u);
  EXPECT_EQ(ev.TakeClosed().size(), 0u);
}

TEST(Events, LeftTheRoadWhileOvertaking) {
  EventDetector ev(kL);
  ev.Update(0.1, Road(1990, true, 1980));
  ev.Update(0.2, {Veh("hdv", kForward, 1981, 8)});
  ASSERT_EQ(ev.attempts().size(), 1u);
  EXPECT_EQ(ev.attempts()[0].outcome, "left");
}

TEST(Collisions, OverlapCrossingAndDeduplication) {
  Scene before = {Veh("a", kForward, 100, 10, false, true), Veh("b", kBackward, 120, 10, true)};
  Scene overlap = {Veh("a", kForward, 100, 10, false, true), Veh("b", kBackward, 103, 10, true)};
  // b (backward) in the forward lane: body [103, 108] overlaps a's [95, 100]? No: 103 > 100.
  EXPECT_TRUE(GeometricCollisions(1, before, overlap).empty());
  overlap[1].x = 98;  // b spans [98, 103], a spans [95, 100]
  auto c = GeometricCollisions(1, before, overlap);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].type, "overlap");
  EXPECT_EQ(c[0].Involved(), "cav-hdv");
  // Passed through each other between steps: centers changed order, no overlap now.
  Scene crossed = {Veh("a", kForward, 130, 10, false, true), Veh("b", kBackward, 90, 10, true)};
  auto x = GeometricCollisions(1, before, crossed);
  ASSERT_EQ(x.size(), 1u);
  EXPECT_EQ(x[0].type, "crossed");
  // Different lanes never collide.
  Scene lanes = {Veh("a", kForward, 100, 10), Veh("b", kBackward, 98, 10)};
  EXPECT_TRUE(GeometricCollisions(1, lanes, lanes).empty());
  CollisionLog log;
  EXPECT_TRUE(log.Add(c[0]));
  EXPECT_FALSE(log.Add(x[0]));  // same pair
  EXPECT_EQ(log.all().size(), 1u);
}

TEST(Metrics, StatsAndWarmup) {
  const SampleStats s = ComputeStats({4, 1, 3, 2});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.std, std::sqrt(1.25), 1e-12);
  EXPECT_DOUBLE_EQ(s.p50, 2);
  EXPECT_DOUBLE_EQ(s.p99, 4);
  EXPECT_DOUBLE_EQ(s.max, 4);
  Metrics m(10, 100, 0.1);
  m.OnStep(5, {Veh("c", kForward, 1, 20, false, true)});
  m.OnStep(15, {Veh("c", kForward, 1, 10, false, true), Veh("h", kForward, 1, 8)});
  Attempt early, late;
  early.start = 5;
  late.start = 20;
  late.end = 23;
  late.success = true;
  late.min_gap_oncoming = 40;
  const nlohmann::json j = m.MetricsJson({early, late}, CollisionLog());
  EXPECT_EQ(j["attempts"], 1);
  EXPECT_EQ(j["successes"], 1);
  EXPECT_DOUBLE_EQ(j["mean_speed_cav"].get<double>(), 10);
  EXPECT_DOUBLE_EQ(j["time_in_oncoming_s"].get<double>(), 3);
  EXPECT_EQ(j["cavs"], 1);
  EXPECT_EQ(j["hdvs"], 1);
}

TEST(Metrics, MeanCavSpeedIsNullWithoutMeasuredCavs) {
  Metrics m(10, 100, 0.1);
  m.OnStep(5, {Veh("c", kForward, 1, 20, false, true)});  // warm-up only
  m.OnStep(15, {Veh("h", kForward, 1, 8)});
  const nlohmann::json j = m.MetricsJson({}, CollisionLog());
  EXPECT_TRUE(j["mean_speed_cav"].is_null()) << j["mean_speed_cav"];
  EXPECT_DOUBLE_EQ(j["mean_speed_hdv"].get<double>(), 8);
}

TEST(Demand, RateAndPenetration) {
  TrafficSettings t;
  t.flow = 30;  // 0.5 veh/s per direction
  t.penetration = 0.4;
  Demand d(t, 0.1, 3);
  int n = 0, cav = 0;
  for (int k = 0; k < 36000; ++k)
    for (const Insertion& in : d.Step()) {
      ++n;
      cav += in.cav;
    }
  EXPECT_NEAR(n / 2.0 / 3600.0, 0.5, 0.02);
  EXPECT_NEAR(static_cast<double>(cav) / n, 0.4, 0.02);
  const auto sc = ParseScenario({"cav:ab:50:10", "hdv:ba:120:6"});
  ASSERT_EQ(sc.size(), 2u);
  EXPECT_TRUE(sc[0].cav);
  EXPECT_EQ(sc[1].dir, kBackward);
  EXPECT_DOUBLE_EQ(sc[1].desired_speed, 6);
  EXPECT_THROW(ParseScenario({"car:ab:1:1"}), config::ConfigError);
}

}  // namespace
}  // namespace overtake::sim
