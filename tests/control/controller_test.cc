// Instance building and the controller (with a test-only fake backend) on hand-made scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/controller.h"
#include "control/instance_builder.h"
#include "control/selection.h"
#include "formulation/instance_io.h"
#include "tests/control/scene_builders.h"

namespace overtake::control {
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
  ControlSettings settings;
  const int accel_horizon = 4;  // the slope projected over 4 steps (cav.accel_horizon), so that it shows
  settings.cautious_leaders = false;  // the paper's prediction for every vehicle
  const VehicleState ego = Veh("cav", kBackward, 1500, 15, false, true);  // s = 500
  const Frame frame{kBackward, kL};
  std::vector<Track> known = {TrackOf(Veh("lead", kBackward, 1460, 10), 0, {9, 9.5, 10}),
                              TrackOf(Veh("onc", kForward, 1300, 12), 0)};
  const auto sel = SelectVehicles(frame, frame.S(ego.x), known);
  const formulation::Instance in = BuildInstance(ego, frame, sel, settings, accel_horizon);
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
  ControlSettings settings;
  const int accel_horizon = 4;  // the slope projected over 4 steps (cav.accel_horizon), so that it shows
  const Frame frame{kForward, kL};
  const VehicleState ego = Veh("cav", kForward, 1496.5, 20, false, true);
  const std::vector<Track> known = {TrackOf(Veh("stopped", kForward, 1551.7, 0.005), 0, {0.4, 0.1, 0.01, 0.005}),
                                    TrackOf(Veh("behind", kForward, 1419.7, 10.4), 0)};
  auto sel = SelectVehicles(frame, frame.S(ego.x), known);
  formulation::Instance in = BuildInstance(ego, frame, sel, settings, accel_horizon);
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
  in = BuildInstance(ego, frame, sel, settings, accel_horizon);
  EXPECT_FALSE(OncomingLaneBlockedByHaltedLeader(in, sel, kForward));
  for (const auto& v : in.vehicles) EXPECT_NE(v.id, kHaltedLeaderId);

  // A leader braking to a stop within the horizon is blocked too (SUMO would refuse later).
  const std::vector<Track> braking = {TrackOf(Veh("brakes", kForward, 1551.7, 3), 0, {9, 7, 5, 3})};
  sel = SelectVehicles(frame, frame.S(ego.x), braking);
  in = BuildInstance(ego, frame, sel, settings, accel_horizon);
  EXPECT_TRUE(OncomingLaneBlockedByHaltedLeader(in, sel, kForward));

  // Already in the oncoming lane: nothing to refuse, no block.
  const VehicleState out = Veh("cav", kForward, 1496.5, 20, true, true);
  sel = SelectVehicles(frame, frame.S(out.x), known);
  in = BuildInstance(out, frame, sel, settings, accel_horizon);
  EXPECT_FALSE(OncomingLaneBlockedByHaltedLeader(in, sel, kForward));

  // A standing oncoming vehicle in the ego's lane is not SUMO's leader: no block.
  const std::vector<Track> oncoming = {TrackOf(Veh("onc", kBackward, 1600, 0, true), 0)};
  sel = SelectVehicles(frame, frame.S(ego.x), oncoming);
  in = BuildInstance(ego, frame, sel, settings, accel_horizon);
  EXPECT_FALSE(OncomingLaneBlockedByHaltedLeader(in, sel, kForward));

  settings.halted_leader_block = false;
  sel = SelectVehicles(frame, frame.S(ego.x), known);
  in = BuildInstance(ego, frame, sel, settings, accel_horizon);
  for (const auto& v : in.vehicles) EXPECT_NE(v.id, kHaltedLeaderId);
}

// Regression (same run, t = 406.5 s): a CAV predicted the CAV ahead, which was starting up
// in stop-and-go traffic, to keep accelerating, closed in at 20 m/s, and hit it when it
// braked. Own-lane leaders are not predicted to accelerate; other vehicles keep the slope.
TEST(InstanceBuilder, OwnLaneLeadersAreNotPredictedToAccelerate) {
  ControlSettings settings;
  const int accel_horizon = 4;  // the slope projected over 4 steps (cav.accel_horizon), so that it shows
  const Frame frame{kForward, kL};
  const VehicleState ego = Veh("cav", kForward, 400, 15, false, true);
  const std::vector<Track> known = {TrackOf(Veh("lead", kForward, 430, 10), 0, {7, 8, 9, 10}),
                                    TrackOf(Veh("follow", kForward, 370, 10), 0, {7, 8, 9, 10}),
                                    TrackOf(Veh("onc", kBackward, 700, 10), 0, {7, 8, 9, 10})};
  const auto sel = SelectVehicles(frame, frame.S(ego.x), known);
  const formulation::Instance in = BuildInstance(ego, frame, sel, settings, accel_horizon);
  ASSERT_EQ(in.vehicles[0].id, "lead");
  for (double v : in.vehicles[0].v) EXPECT_DOUBLE_EQ(v, 10.0);
  ASSERT_EQ(in.vehicles[1].id, "follow");
  EXPECT_DOUBLE_EQ(in.vehicles[1].v[4], 14.0);
  ASSERT_EQ(in.vehicles[2].id, "onc");
  EXPECT_DOUBLE_EQ(in.vehicles[2].v[4], 14.0);
  // A braking leader keeps its deceleration.
  const std::vector<Track> braking = {TrackOf(Veh("lead", kForward, 430, 10), 0, {13, 12, 11, 10})};
  const auto sel2 = SelectVehicles(frame, frame.S(ego.x), braking);
  EXPECT_DOUBLE_EQ(BuildInstance(ego, frame, sel2, settings, accel_horizon).vehicles[0].v[4], 6.0);
}

TEST(Controller, WarmStartAfterAPlanAndFallbackWithoutOne) {
  auto fake = std::make_unique<FakeBackend>();
  FakeBackend* raw = fake.get();
  raw->statuses = {solvers::Status::kOptimal,    solvers::Status::kOptimal,    solvers::Status::kInfeasible,
                   solvers::Status::kInfeasible, solvers::Status::kInfeasible, solvers::Status::kOptimal};
  ControlSettings cs;
  // The fake's "infeasible" after a feasible plan is one no exact backend returns: the shifted
  // plan still satisfies (C1)-(C4). Stage 0 is off here (its own test below).
  cs.fallback_previous_plan = false;
  Controller controller(std::move(fake), cs);
  formulation::Instance in;
  in.ego.v = 10;
  Decision d1 = controller.Decide("c", in);
  EXPECT_EQ(d1.fallback, FallbackKind::kNone);
  EXPECT_DOUBLE_EQ(d1.target_speed, 9.0);
  Decision d2 = controller.Decide("c", in);
  EXPECT_EQ(d2.fallback, FallbackKind::kNone);
  Decision d3 = controller.Decide("c", in);  // infeasible, relaxed re-solve infeasible too
  EXPECT_EQ(d3.fallback, FallbackKind::kBrake);
  EXPECT_DOUBLE_EQ(d3.target_speed, 10 - cs.fallback_decel * 0.5);
  Decision d4 = controller.Decide("c", in);  // infeasible; relaxed re-solve finds a plan
  EXPECT_EQ(d4.fallback, FallbackKind::kRelaxed);
  ASSERT_EQ(raw->had_warm_start.size(), 6u);
  EXPECT_EQ(raw->had_warm_start, (std::vector<bool>{false, true, true, false, false, false}));
  EXPECT_DOUBLE_EQ(raw->seen[3].margins.nominal, cs.margins.nominal * cs.fallback_margin_scale);
}

// Fallback stage 0: a solve that fails (error, or a limit without a plan) keeps the previous
// plan, shifted by one period each time, while it passes the feasibility check on the
// current instance; once it fails the check, stage 1 and 2 decide as before.
TEST(Controller, FallbackFollowsThePreviousPlanWhileItStaysFeasible) {
  auto fake = std::make_unique<FakeBackend>();
  FakeBackend* raw = fake.get();
  raw->statuses = {solvers::Status::kOptimal, solvers::Status::kError};  // then errors only
  ControlSettings cs;
  Controller controller(std::move(fake), cs);
  formulation::Instance in;
  in.ego.v = 10;
  const Decision d1 = controller.Decide("c", in);  // the fake's plan: u = 9, 8, 7, ... (1 m/s per step)
  ASSERT_EQ(d1.fallback, FallbackKind::kNone);
  const Decision d2 = controller.Decide("c", in);  // error: u(2..H) of d1's plan
  EXPECT_EQ(d2.fallback, FallbackKind::kPrevious);
  EXPECT_EQ(d2.plan, PlanKind::kPaper);
  EXPECT_EQ(d2.solution.status, solvers::Status::kError);
  EXPECT_DOUBLE_EQ(d2.target_speed, 8.0);
  EXPECT_EQ(d2.target_lane, 0);
  EXPECT_EQ(raw->seen.size(), 2u) << "stage 0 needs no re-solve";
  const Decision d3 = controller.Decide("c", in);  // shifted once more
  EXPECT_EQ(d3.fallback, FallbackKind::kPrevious);
  EXPECT_DOUBLE_EQ(d3.target_speed, 7.0);
  // A standing vehicle 12 m ahead: the shifted plan (7 m/s braking by 1 m/s per step) runs
  // into it, so (C1) fails; the relaxed re-solve errs as well, and the braking rule decides.
  formulation::Vehicle stopped;
  stopped.lane = 0;
  stopped.s.assign(in.horizon + 1, in.ego.s + 12);
  stopped.v.assign(in.horizon + 1, 0.0);
  formulation::Instance blocked = in;
  blocked.vehicles = {stopped};
  const Decision d4 = controller.Decide("c", blocked);
  EXPECT_EQ(d4.fallback, FallbackKind::kBrake);
  EXPECT_EQ(raw->seen.size(), 5u) << "the period's solve and the relaxed re-solve";
  // The previous plan is gone after the braking rule: a later error falls through to it again.
  EXPECT_EQ(controller.Decide("c", in).fallback, FallbackKind::kBrake);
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

}  // namespace
}  // namespace overtake::control
