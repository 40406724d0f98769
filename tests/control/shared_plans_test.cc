// Plan sharing (v2v.share_plans): the plan message (encode, shift by age, expiry), its channel
// (delay, range, loss, retraction, right-of-way claims), and the predictions made from it
// (one instance vehicle per lane visited, inert elsewhere), with the right-of-way rule.
#include <gtest/gtest.h>

#include <cmath>

#include "control/candidate_problems.h"
#include "control/instance_builder.h"
#include "control/plan_prediction.h"
#include "control/shared_plans.h"
#include "control/stay_plan.h"
#include "control/virtual_obstacles.h"
#include "tests/control/scene_builders.h"

namespace overtake::control {
namespace {

using testing::Veh;

constexpr double kTs = 0.5;
constexpr int kH = 6;

// A CAV plan of kH steps: speeds u(1..H) and lanes D(1..H) in its own frame.
SharedPlan Planned(const VehicleState& cav, std::vector<double> u, std::vector<int> d, double time = 0.0) {
  return EncodePlan(cav, u, d, kTs, time);
}

TEST(SharedPlan, EncodesPositionsByTheTrapezoidRuleAndPhysicalLanes) {
  const VehicleState ab = Veh("cav.ab.1", kForward, 100, 10, false, true);
  const SharedPlan p = Planned(ab, {12, 14, 14, 14, 14, 14}, {0, 1, 1, 1, 0, 0});
  ASSERT_EQ(p.Horizon(), kH);
  EXPECT_DOUBLE_EQ(p.speed[0], 10);
  EXPECT_DOUBLE_EQ(p.x[0], 100);
  EXPECT_DOUBLE_EQ(p.x[1], 100 + kTs * (10 + 12) / 2);    // 105.5
  EXPECT_DOUBLE_EQ(p.x[2], p.x[1] + kTs * (12 + 14) / 2);  // 112.0
  EXPECT_EQ(p.lane, (std::vector<int>{0, 0, 1, 1, 1, 0, 0}));
  EXPECT_TRUE(p.UsesOncomingLane());
  // B -> A: positions decrease, and its own lane is physical lane 1.
  const VehicleState ba = Veh("cav.ba.1", kBackward, 900, 10, false, true);
  const SharedPlan q = Planned(ba, {10, 10, 10, 10, 10, 10}, {0, 0, 1, 0, 0, 0});
  EXPECT_DOUBLE_EQ(q.x[1], 895);
  EXPECT_DOUBLE_EQ(q.x[kH], 900 - 10 * kTs * kH);
  EXPECT_EQ(q.lane, (std::vector<int>{1, 1, 1, 0, 1, 1, 1}));
  EXPECT_FALSE(Planned(ba, {10, 10, 10, 10, 10, 10}, {0, 0, 0, 0, 0, 0}).UsesOncomingLane());
}

TEST(SharedPlan, ShiftsByItsAgeAndHoldsItsLastStep) {
  const VehicleState ab = Veh("cav.ab.1", kForward, 100, 10, false, true);
  const SharedPlan p = Planned(ab, {12, 14, 16, 16, 16, 16}, {1, 1, 0, 0, 0, 1}, 3.0);
  const SharedPlan same = PlanAt(p, 3.0);
  EXPECT_EQ(same.x, p.x);
  const SharedPlan one = PlanAt(p, 3.5);
  EXPECT_DOUBLE_EQ(one.time, 3.5);
  for (int j = 0; j < kH; ++j) {
    EXPECT_DOUBLE_EQ(one.x[j], p.x[j + 1]) << j;
    EXPECT_DOUBLE_EQ(one.speed[j], p.speed[j + 1]) << j;
    EXPECT_EQ(one.lane[j], p.lane[j + 1]) << j;
  }
  EXPECT_DOUBLE_EQ(one.x[kH], p.x[kH] + 16 * kTs);  // the last speed held
  EXPECT_EQ(one.lane[kH], 1);                       // the last lane held
  const SharedPlan three = PlanAt(p, 4.5);
  EXPECT_DOUBLE_EQ(three.x[kH], p.x[kH] + 3 * 16 * kTs);
  EXPECT_DOUBLE_EQ(three.x[2], p.x[5]);
}

TEST(SharedPlan, ExpiresAfterItsMaximumAge) {
  const SharedPlan p = Planned(Veh("c", kForward, 0, 10, false, true), std::vector<double>(kH, 10),
                               std::vector<int>(kH, 0), 2.0);
  EXPECT_TRUE(Usable(p, 2.0, 1.0));
  EXPECT_TRUE(Usable(p, 3.0, 1.0));
  EXPECT_FALSE(Usable(p, 3.5, 1.0));
  SharedPlan retraction;
  retraction.time = 2.0;
  EXPECT_FALSE(Usable(retraction, 2.0, 1.0));
}

ChannelSettings Links(int delay_periods = 0, double range = 300, double loss = 0) {
  ChannelSettings c;
  c.delay_periods = delay_periods;
  c.range = range;
  c.loss = loss;
  return c;
}

SharedPlan Cruise(const std::string& id, double x, double time, int lane_d = 0) {
  return Planned(Veh(id, kForward, x, 10, false, true), std::vector<double>(kH, 10), std::vector<int>(kH, lane_d),
                 time);
}

TEST(PlanChannel, DeliversAfterTheDelayShiftedToNow) {
  PlanChannel now(Links(0), kTs, 1);
  now.Post(Cruise("a", 100, 0.0));
  auto got = now.Deliver("b", 50, 0.0, 1.0);
  ASSERT_EQ(got.count("a"), 1u);
  EXPECT_DOUBLE_EQ(got.at("a").x[0], 100);
  EXPECT_EQ(now.Deliver("a", 100, 0.0, 1.0).size(), 0u);  // not to itself

  PlanChannel late(Links(1), kTs, 1);
  late.Post(Cruise("a", 100, 0.0));
  EXPECT_EQ(late.Deliver("b", 50, 0.0, 1.0).size(), 0u);
  late.Post(Cruise("a", 105, 0.5));
  got = late.Deliver("b", 50, 0.5, 1.0);
  ASSERT_EQ(got.count("a"), 1u);
  EXPECT_DOUBLE_EQ(got.at("a").time, 0.5);        // the plan made at 0, shifted one step
  EXPECT_DOUBLE_EQ(got.at("a").x[0], 100 + 10 * kTs);
}

TEST(PlanChannel, KeepsTheLastPlanReceivedUntilItExpires) {
  PlanChannel c(Links(0, 100), kTs, 1);
  c.Post(Cruise("a", 100, 0.0));
  EXPECT_EQ(c.Deliver("b", 50, 0.0, 1.0).count("a"), 1u);
  // The next plans are sent from out of range: the receiver keeps the old one, shifted.
  c.Post(Cruise("a", 300, 0.5));
  auto got = c.Deliver("b", 50, 0.5, 1.0);
  ASSERT_EQ(got.count("a"), 1u);
  EXPECT_DOUBLE_EQ(got.at("a").x[0], 105);
  c.Post(Cruise("a", 305, 1.0));
  EXPECT_EQ(c.Deliver("b", 50, 1.0, 1.0).count("a"), 1u);
  c.Post(Cruise("a", 310, 1.5));
  EXPECT_EQ(c.Deliver("b", 50, 1.5, 1.0).count("a"), 0u);  // 1.5 s old: regression again
}

TEST(PlanChannel, LostPlansAndRetractionsLeaveTheReceiverWithout) {
  PlanChannel lossy(Links(0, 300, 1.0), kTs, 1);
  lossy.Post(Cruise("a", 100, 0.0));
  EXPECT_EQ(lossy.Deliver("b", 50, 0.0, 1.0).size(), 0u);

  PlanChannel c(Links(0), kTs, 1);
  c.Post(Cruise("a", 100, 0.0));
  EXPECT_EQ(c.Deliver("b", 50, 0.0, 1.0).count("a"), 1u);
  SharedPlan retraction;
  retraction.sender = "a";
  retraction.time = 0.5;
  c.Post(retraction);
  EXPECT_EQ(c.Deliver("b", 50, 0.5, 1.0).count("a"), 0u);
  // Half the plans lost: over many periods some arrive and some do not.
  PlanChannel half(Links(0, 300, 0.5), kTs, 7);
  int delivered = 0;
  for (int k = 0; k < 200; ++k) {
    half.Post(Cruise("a", 100, k * kTs));
    auto got = half.Deliver("b", 50, k * kTs, 0.0);  // max age 0: only this period's plan
    delivered += static_cast<int>(got.count("a"));
  }
  EXPECT_GT(delivered, 60);
  EXPECT_LT(delivered, 140);
}

TEST(PlanChannel, AClaimLastsWhileConsecutivePlansUseTheOncomingLane) {
  PlanChannel c(Links(0), kTs, 1);
  c.Post(Cruise("a", 100, 0.0));
  EXPECT_EQ(c.ClaimOf("a"), kNoClaim);
  c.Post(Cruise("a", 105, 0.5, 1));
  EXPECT_DOUBLE_EQ(c.ClaimOf("a"), 0.5);
  c.Post(Cruise("a", 110, 1.0, 1));
  EXPECT_DOUBLE_EQ(c.ClaimOf("a"), 0.5);
  EXPECT_DOUBLE_EQ(c.Deliver("b", 50, 1.0, 1.0).at("a").claim_time, 0.5);
  c.Post(Cruise("a", 115, 1.5, 0));
  EXPECT_EQ(c.ClaimOf("a"), kNoClaim);
  c.Post(Cruise("a", 120, 2.0, 1));
  EXPECT_DOUBLE_EQ(c.ClaimOf("a"), 2.0);
}

formulation::Instance EgoAt(double s, double v = 15) {
  formulation::Instance in;
  in.horizon = kH;
  in.dt = kTs;
  in.ego = {s, v, formulation::kOwnLane, 5};
  return in;
}

TEST(PlanPrediction, OneVehiclePerLaneVisitedInertElsewhere) {
  const Frame frame{kForward, 2000};
  const formulation::Instance in = EgoAt(100);
  // A same-direction CAV ahead in the oncoming lane, back in its own lane from step 3 on.
  const SharedPlan p = Planned(Veh("c", kForward, 150, 20, true, true), std::vector<double>(kH, 20),
                               {1, 1, 0, 0, 0, 0});
  const auto oncoming = PlannedVehicle(p, frame, formulation::kOncomingLane, in);
  const auto own = PlannedVehicle(p, frame, formulation::kOwnLane, in);
  ASSERT_TRUE(oncoming && own);
  // Lanes at steps 0..6: 1 1 1 0 0 0 0; at step 2 it changes right after: in both lanes.
  for (int j = 0; j <= kH; ++j) {
    const bool in_oncoming = j <= 2, in_own = j >= 2;
    EXPECT_EQ(!IsInert(in, oncoming->s[j]), in_oncoming) << j;
    EXPECT_EQ(!IsInert(in, own->s[j]), in_own) << j;
    if (in_own) {
      EXPECT_DOUBLE_EQ(own->s[j], 150 + 20 * kTs * j);
    }
    EXPECT_DOUBLE_EQ(own->v[j], 20);
  }
  EXPECT_EQ(FirstPresentStep(in, *own), 2);
  EXPECT_EQ(LastPresentStep(in, *oncoming), 2);
  // An opposite-direction CAV's reference is its front, facing the ego: S(x) + its length.
  const SharedPlan q = Planned(Veh("d", kBackward, 400, 10, false, true), std::vector<double>(kH, 10),
                               std::vector<int>(kH, 0));
  const auto head_on = PlannedVehicle(q, frame, formulation::kOncomingLane, in);
  ASSERT_TRUE(head_on);
  EXPECT_DOUBLE_EQ(head_on->s[0], 405);
  EXPECT_DOUBLE_EQ(head_on->s[kH], 405 - 10 * kTs * kH);
  EXPECT_FALSE(PlannedVehicle(q, frame, formulation::kOwnLane, in));  // never in the ego's lane
}

TEST(PlanPrediction, BuildInstanceUsesThePlanAndAddsItsOtherLane) {
  const Frame frame{kForward, 2000};
  const VehicleState ego = Veh("ego", kForward, 100, 15, false, true);
  // A CAV leader accelerating by its plan, pulling out at step 2: regression would hold its
  // speed (cautious leaders); the plan is known.
  const VehicleState lead = Veh("lead", kForward, 140, 10, false, true);
  const SharedPlan p = Planned(lead, {12, 14, 16, 18, 20, 20}, {0, 1, 1, 1, 1, 1});
  PlanMap plans{{"lead", p}};
  std::vector<Selected> selected = SelectVehicles(frame, 100, {testing::TrackOf(lead, 0)});
  ControlSettings k;
  k.horizon = kH;
  MarkPlanned(selected, plans, frame, kH, kTs);
  ASSERT_EQ(selected.size(), 1u);
  EXPECT_TRUE(selected[0].planned);
  const formulation::Instance in = BuildInstance(ego, frame, selected, k, 4, &plans);
  ASSERT_EQ(in.vehicles.size(), 3u);  // the leader in both lanes, then the road-end wall
  EXPECT_EQ(in.vehicles[0].lane, formulation::kOwnLane);
  EXPECT_EQ(in.vehicles[0].v, p.speed);
  EXPECT_DOUBLE_EQ(in.vehicles[0].s[1], p.x[1]);
  EXPECT_TRUE(IsInert(in, in.vehicles[0].s[2]));
  EXPECT_EQ(in.vehicles[1].id, "lead");
  EXPECT_EQ(in.vehicles[1].lane, formulation::kOncomingLane);
  EXPECT_TRUE(IsInert(in, in.vehicles[1].s[0]));
  EXPECT_DOUBLE_EQ(in.vehicles[1].s[3], p.x[3]);
  EXPECT_EQ(in.vehicles[2].id, kRoadEndId);
  // Without the plan: regressed, one vehicle, and the cautious rule holds the leader's speed.
  std::vector<Selected> unplanned = SelectVehicles(frame, 100, {testing::TrackOf(lead, 0)});
  const formulation::Instance reg = BuildInstance(ego, frame, unplanned, k, 4);
  ASSERT_EQ(reg.vehicles.size(), 2u);
  EXPECT_DOUBLE_EQ(reg.vehicles[0].v[kH], 10);
  // A plan of another horizon does not fit: regression.
  PlanMap longer{{"lead", Planned(lead, std::vector<double>(kH + 1, 10), std::vector<int>(kH + 1, 0))}};
  MarkPlanned(unplanned, longer, frame, kH, kTs);
  EXPECT_FALSE(unplanned[0].planned);
}

TEST(PlanPrediction, ShrinkingOwnLaneMarginsLeavesInertStepsAlone) {
  formulation::Instance in = EgoAt(100, 15);
  // A planned vehicle that enters the own lane behind the ego at step 3 (inert before).
  formulation::Vehicle v;
  v.id = "returning";
  v.lane = formulation::kOwnLane;
  for (int j = 0; j <= kH; ++j) {
    v.s.push_back(j < 3 ? InertPosition(in) : 100 + 15 * kTs * j - 8);
    v.v.push_back(15);
  }
  in.vehicles = {v};
  const formulation::Plan brake = StayAndBrakePlan(in, 4.5);
  EXPECT_GT(ShrinkOwnLaneMargins(in, brake), 0);
  for (int j = 0; j < 3; ++j) EXPECT_TRUE(IsInert(in, in.vehicles[0].s[j])) << j;
  const std::vector<double> s = formulation::EgoPositions(in, brake.u);
  for (int j = 3; j <= kH; ++j) EXPECT_LT(in.vehicles[0].s[j], s[j]) << j;  // still behind the ego
}

TEST(PlanPrediction, HeadOnTimeCountsTheStepsAPlannedVehicleStandsInTheLane) {
  formulation::Instance in = EgoAt(100);
  // An opposite-direction CAV that returns to its own lane (the ego's oncoming lane) at step 2, 300 m ahead.
  formulation::Vehicle v;
  v.lane = formulation::kOncomingLane;
  v.length = 5;
  for (int j = 0; j <= kH; ++j) {
    v.s.push_back(j < 2 ? InertPosition(in) : 400 - 10 * kTs * j);
    v.v.push_back(10);
  }
  in.vehicles = {v};
  KeepHeadOnTime(1.0, in);
  EXPECT_DOUBLE_EQ(in.vehicles[0].length, 5 + 1.0 * (10 + in.limits.v_max));
}

Situation OwnLaneSituation(const PlanMap& plans, double own_claim = kNoClaim) {
  Situation s;
  s.ego = Veh("cav.ab.2", kForward, 100, 15, false, true);
  s.frame = Frame{kForward, 2000};
  s.instance = EgoAt(100);
  s.plans = plans;
  s.own_claim = own_claim;
  return s;
}

TEST(RightOfWay, AHeadOnClaimWithPriorityMakesTheEgoYield) {
  // A B->A CAV 50 m ahead in its own lane (the ego's oncoming lane), planning to pull out
  // into the ego's lane at step 3.
  SharedPlan p = Planned(Veh("cav.ba.1", kBackward, 150, 12, false, true), std::vector<double>(kH, 14),
                         {0, 0, 1, 1, 1, 1});
  p.claim_time = 4.0;
  EXPECT_TRUE(OvertakerComing(OwnLaneSituation({{p.sender, p}})));
  EXPECT_TRUE(OvertakerComing(OwnLaneSituation({{p.sender, p}}, 4.5)));   // the ego's claim is later
  EXPECT_FALSE(OvertakerComing(OwnLaneSituation({{p.sender, p}}, 3.5)));  // the ego claimed first
  // Equal claims: the smaller id keeps it ("cav.ba.1" < "cav.ab.2" is false).
  EXPECT_FALSE(OvertakerComing(OwnLaneSituation({{p.sender, p}}, 4.0)));
  // Beyond the ego's reach v̄ Ts H = 60 m: no yield.
  SharedPlan far = Planned(Veh("cav.ba.1", kBackward, 800, 12, false, true), std::vector<double>(kH, 14),
                           {0, 0, 1, 1, 1, 1});
  far.claim_time = 4.0;
  EXPECT_FALSE(OvertakerComing(OwnLaneSituation({{far.sender, far}})));
  // A plan that stays in its own lane claims nothing of the ego's lane.
  const SharedPlan stays = Planned(Veh("cav.ba.1", kBackward, 150, 12, false, true), std::vector<double>(kH, 14),
                                   std::vector<int>(kH, 0));
  EXPECT_FALSE(OvertakerComing(OwnLaneSituation({{stays.sender, stays}})));
  // One returning to its own lane now (in the ego's lane only at step 0) claims nothing.
  SharedPlan back = Planned(Veh("cav.ba.1", kBackward, 150, 12, true, true), std::vector<double>(kH, 14),
                            std::vector<int>(kH, 0));
  ASSERT_EQ(back.lane[0], 0);  // the ego's lane now
  EXPECT_FALSE(OvertakerComing(OwnLaneSituation({{back.sender, back}})));
  // A same-direction CAV overtaking ahead never makes the ego yield: its plan is an obstacle.
  SharedPlan platoon = Planned(Veh("cav.ab.1", kForward, 130, 15, true, true), std::vector<double>(kH, 18),
                               std::vector<int>(kH, 1));
  platoon.claim_time = 1.0;
  EXPECT_FALSE(OvertakerComing(OwnLaneSituation({{platoon.sender, platoon}})));
}

}  // namespace
}  // namespace overtake::control
