// Instance building, the controller (with a test-only fake backend), events, collisions,
// and metrics on hand-made scenes (the output files: tests/io).
#include <gtest/gtest.h>

#include <cmath>

#include "formulation/instance_io.h"
#include "sim/collisions.h"
#include "sim/controller.h"
#include "sim/demand.h"
#include "sim/events.h"
#include "sim/instance_builder.h"
#include "sim/metrics.h"
#include "sim/selection.h"
#include "tests/sim/scene_builders.h"

namespace overtake::sim {
namespace {

using testing::TrackOf;
using testing::Veh;
constexpr double kL = 2000.0;

// A fake backend that returns a fixed status and a constant plan, and records its calls.
class FakeBackend : public solvers::Backend {
 public:
  std::vector<solvers::Status> statuses;  // one per call (the last repeats)
  std::vector<formulation::Instance> seen;
  std::vector<bool> had_warm_start;
  std::string_view name() const override { return "fake"; }
  bool IsExact(const formulation::Instance&) const override { return false; }

 protected:
  double TimeLimitMs() const override { return 1000; }

 private:
  solvers::Solution SolveValidated(const formulation::Instance& in, const solvers::SolveOptions& options,
                                   const solvers::Deadline&) override {
    seen.push_back(in);
    had_warm_start.push_back(options.warm_start != nullptr);
    solvers::Solution s;
    s.status = statuses.empty() ? solvers::Status::kFeasible
                                : statuses[std::min(seen.size(), statuses.size()) - 1];
    s.message = "";
    if (solvers::HasPlan(s.status)) {
      // Brake gently in the current lane: feasible for the scenes below.
      double u = in.ego.v;
      for (int j = 0; j < in.horizon; ++j) {
        u = std::max(0.0, u - 1.0);
        s.plan.u.push_back(u);
        s.plan.lane.push_back(in.ego.lane);
      }
      s.objective = formulation::Objective(in, s.plan);
    }
    return s;
  }
};

TEST(InstanceBuilder, OwnFrameWithPredictionsAndRoadEnd) {
  SimulationSettings settings;
  settings.control.cautious_leaders = false;  // the paper's prediction for every vehicle
  const VehicleState ego = Veh("cav", kBackward, 1500, 15, false, true);  // s = 500
  const Frame frame{kBackward, kL};
  std::vector<Track> known = {TrackOf(Veh("lead", kBackward, 1460, 10), 0, {9, 9.5, 10}),
                              TrackOf(Veh("onc", kForward, 1300, 12), 0)};
  const auto sel = SelectVehicles(frame, frame.S(ego.x), known);
  const formulation::Instance in = BuildInstance(ego, frame, sel, settings);
  formulation::ValidateInstance(in);
  EXPECT_EQ(in.horizon, 20);
  EXPECT_DOUBLE_EQ(in.dt, 0.5);
  EXPECT_DOUBLE_EQ(in.ego.s, 500);
  EXPECT_EQ(in.ego.lane, 0);
  ASSERT_EQ(in.vehicles.size(), 3u);  // lead, onc, road end
  const formulation::Vehicle& lead = in.vehicles[0];
  EXPECT_EQ(lead.lane, 0);
  EXPECT_DOUBLE_EQ(lead.s[0], 540);
  EXPECT_DOUBLE_EQ(lead.v[1], 10.5);  // slope 0.5 per step
  EXPECT_GT(lead.s[20], lead.s[0]);
  const formulation::Vehicle& onc = in.vehicles[1];
  EXPECT_EQ(onc.lane, 1);
  EXPECT_DOUBLE_EQ(onc.s[0], 705);    // S(1300) + length
  EXPECT_DOUBLE_EQ(onc.s[1], 699);    // ŝ decreases by Ts v
  EXPECT_EQ(in.vehicles[2].id, kRoadEndId);
  EXPECT_EQ(in.vehicles[2].lane, 1);
  EXPECT_DOUBLE_EQ(in.vehicles[2].s[0] - in.vehicles[2].length, kL);
}

// Regression (paper.toml, flow 12/min, single, seed 2, t = 600.6 s): cav.ab.27 at 20 m/s
// planned to swerve into the oncoming lane at the last moment past hdv.ab.73, standing at
// the back of a queue; SUMO refuses a change to the opposite lane behind a leader halting
// >= 1 s, and the CAV hit it. The oncoming lane is now blocked in such an instance.
TEST(InstanceBuilder, HaltedLeaderBlocksTheOncomingLane) {
  SimulationSettings settings;
  const Frame frame{kForward, kL};
  const VehicleState ego = Veh("cav", kForward, 1496.5, 20, false, true);
  const std::vector<Track> known = {TrackOf(Veh("stopped", kForward, 1551.7, 0.005), 0, {0.4, 0.1, 0.01, 0.005}),
                                    TrackOf(Veh("behind", kForward, 1419.7, 10.4), 0)};
  auto sel = SelectVehicles(frame, frame.S(ego.x), known);
  formulation::Instance in = BuildInstance(ego, frame, sel, settings);
  formulation::ValidateInstance(in);
  EXPECT_TRUE(OncomingLaneBlockedByHaltedLeader(in, sel, kForward));
  ASSERT_EQ(in.vehicles.size(), 4u);  // stopped, behind, block, road end
  const formulation::Vehicle& block = in.vehicles[2];
  EXPECT_EQ(block.id, kHaltedLeaderId);
  EXPECT_EQ(block.lane, formulation::kOncomingLane);
  EXPECT_DOUBLE_EQ(block.s[0] - block.length, 1496.5 - 50);  // from behind the ego
  EXPECT_DOUBLE_EQ(block.s[20], 1551.7 + 1000);               // to far past the leader
  EXPECT_DOUBLE_EQ(block.v[20], 0.0);

  // A moving leader: no block (overtaking stays possible).
  const std::vector<Track> moving = {TrackOf(Veh("slow", kForward, 1551.7, 6), 0, {6, 6, 6, 6})};
  sel = SelectVehicles(frame, frame.S(ego.x), moving);
  in = BuildInstance(ego, frame, sel, settings);
  EXPECT_FALSE(OncomingLaneBlockedByHaltedLeader(in, sel, kForward));
  for (const auto& v : in.vehicles) EXPECT_NE(v.id, kHaltedLeaderId);

  // A leader braking to a stop within the horizon is blocked too (SUMO would refuse later).
  const std::vector<Track> braking = {TrackOf(Veh("brakes", kForward, 1551.7, 3), 0, {9, 7, 5, 3})};
  sel = SelectVehicles(frame, frame.S(ego.x), braking);
  in = BuildInstance(ego, frame, sel, settings);
  EXPECT_TRUE(OncomingLaneBlockedByHaltedLeader(in, sel, kForward));

  // Already in the oncoming lane: nothing to refuse, no block.
  const VehicleState out = Veh("cav", kForward, 1496.5, 20, true, true);
  sel = SelectVehicles(frame, frame.S(out.x), known);
  in = BuildInstance(out, frame, sel, settings);
  EXPECT_FALSE(OncomingLaneBlockedByHaltedLeader(in, sel, kForward));

  // A standing oncoming vehicle in the ego's lane is not SUMO's leader: no block.
  const std::vector<Track> oncoming = {TrackOf(Veh("onc", kBackward, 1600, 0, true), 0)};
  sel = SelectVehicles(frame, frame.S(ego.x), oncoming);
  in = BuildInstance(ego, frame, sel, settings);
  EXPECT_FALSE(OncomingLaneBlockedByHaltedLeader(in, sel, kForward));

  settings.control.halted_leader_block = false;
  sel = SelectVehicles(frame, frame.S(ego.x), known);
  in = BuildInstance(ego, frame, sel, settings);
  for (const auto& v : in.vehicles) EXPECT_NE(v.id, kHaltedLeaderId);
}

// Regression (same run, t = 406.5 s): a CAV predicted the CAV ahead, which was starting up
// in stop-and-go traffic, to keep accelerating, closed in at 20 m/s, and hit it when it
// braked. Own-lane leaders are not predicted to accelerate; other vehicles keep the slope.
TEST(InstanceBuilder, OwnLaneLeadersAreNotPredictedToAccelerate) {
  SimulationSettings settings;
  const Frame frame{kForward, kL};
  const VehicleState ego = Veh("cav", kForward, 400, 15, false, true);
  const std::vector<Track> known = {TrackOf(Veh("lead", kForward, 430, 10), 0, {7, 8, 9, 10}),
                                    TrackOf(Veh("follow", kForward, 370, 10), 0, {7, 8, 9, 10}),
                                    TrackOf(Veh("onc", kBackward, 700, 10), 0, {7, 8, 9, 10})};
  const auto sel = SelectVehicles(frame, frame.S(ego.x), known);
  const formulation::Instance in = BuildInstance(ego, frame, sel, settings);
  ASSERT_EQ(in.vehicles[0].id, "lead");
  for (double v : in.vehicles[0].v) EXPECT_DOUBLE_EQ(v, 10.0);
  ASSERT_EQ(in.vehicles[1].id, "follow");
  EXPECT_DOUBLE_EQ(in.vehicles[1].v[4], 14.0);
  ASSERT_EQ(in.vehicles[2].id, "onc");
  EXPECT_DOUBLE_EQ(in.vehicles[2].v[4], 14.0);
  // A braking leader keeps its deceleration.
  const std::vector<Track> braking = {TrackOf(Veh("lead", kForward, 430, 10), 0, {13, 12, 11, 10})};
  const auto sel2 = SelectVehicles(frame, frame.S(ego.x), braking);
  EXPECT_DOUBLE_EQ(BuildInstance(ego, frame, sel2, settings).vehicles[0].v[4], 6.0);
}

TEST(Controller, WarmStartAfterAPlanAndFallbackWithoutOne) {
  auto fake = std::make_unique<FakeBackend>();
  FakeBackend* raw = fake.get();
  raw->statuses = {solvers::Status::kOptimal,    solvers::Status::kOptimal,    solvers::Status::kInfeasible,
                   solvers::Status::kInfeasible, solvers::Status::kInfeasible, solvers::Status::kOptimal};
  ControlSettings cs;
  Controller controller(std::move(fake), cs);
  formulation::Instance in;
  in.ego.v = 10;
  Decision d1 = controller.Decide("c", in);
  EXPECT_FALSE(d1.fallback);
  EXPECT_DOUBLE_EQ(d1.target_speed, 9.0);
  Decision d2 = controller.Decide("c", in);
  EXPECT_FALSE(d2.fallback);
  Decision d3 = controller.Decide("c", in);  // infeasible, relaxed re-solve infeasible too
  EXPECT_TRUE(d3.fallback);
  EXPECT_EQ(d3.fallback_kind, 2);
  EXPECT_DOUBLE_EQ(d3.target_speed, 10 - cs.fallback_decel * 0.5);
  Decision d4 = controller.Decide("c", in);  // infeasible; relaxed re-solve finds a plan
  EXPECT_EQ(d4.fallback_kind, 1);
  ASSERT_EQ(raw->had_warm_start.size(), 6u);
  EXPECT_EQ(raw->had_warm_start, (std::vector<bool>{false, true, true, false, false, false}));
  EXPECT_DOUBLE_EQ(raw->seen[3].margins.nominal, cs.margins.nominal * cs.fallback_margin_scale);
}

TEST(Controller, ShiftPlan) {
  formulation::Plan p{{1, 2, 3}, {0, 1, 1}};
  const formulation::Plan s = ShiftPlan(p);
  EXPECT_EQ(s.u, (std::vector<double>{2, 3, 3}));
  EXPECT_EQ(s.lane, (std::vector<int>{1, 1, 1}));
}

TEST(Fallback, ReturnsWhenTheOwnLaneGapAllowsElseBrakes) {
  ControlSettings cs;
  formulation::Instance in;
  in.ego = {100, 15, 1, 5};
  formulation::Vehicle passed;
  passed.lane = 0;
  passed.s.assign(21, 80);
  passed.v.assign(21, 8);
  in.vehicles = {passed};
  EXPECT_EQ(FallbackDecision(in, cs).target_lane, 0);  // 15 m behind, slower: free
  in.vehicles[0].s.assign(21, 97);                     // alongside
  const Decision d = FallbackDecision(in, cs);
  EXPECT_EQ(d.target_lane, 1);
  EXPECT_DOUBLE_EQ(d.target_speed, 13);
  // A slower leader 3 m ahead of the CAV's front at 15 vs 5 m/s: not free (needs 2 + 100/18 m).
  in.vehicles[0].s.assign(21, 108);
  in.vehicles[0].v.assign(21, 5);
  EXPECT_EQ(FallbackDecision(in, cs).target_lane, 1);
}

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
