// Cooperative perception of the oncoming lane: rear covers, the chain of covers through known
// vehicles, ageing, the road end, and the unseen oncoming vehicle held behind a known one.
#include <gtest/gtest.h>

#include <algorithm>

#include "control/candidate_problems.h"
#include "control/controller.h"
#include "control/coverage.h"
#include "control/instance_builder.h"
#include "control/perception.h"
#include "control/relay.h"
#include "control/virtual_obstacles.h"
#include "formulation/feasibility.h"
#include "solvers/registry.h"
#include "tests/control/scene_builders.h"

namespace overtake::control {
namespace {

using testing::Veh;
constexpr double kL = 2000.0;
constexpr double kFarEnd = 250;  // m: the unbounded model needs more, the held one passes

const Coverage* Find(const std::vector<Coverage>& covers, int lane, double from, double to) {
  for (const Coverage& c : covers)
    if (c.lane == lane && std::abs(c.from_x - from) < 1e-9 && std::abs(c.to_x - to) < 1e-9) return &c;
  return nullptr;
}

TEST(RearCover, RunsBackToTheSensedFollowerAndMirrorsTheOcclusion) {
  // A forward CAV at 500 in lane 0, its follower's front at 440 (|z_f| = 60).
  const Scene scene = {Veh("cav", kForward, 500, 15, false, true), Veh("f", kForward, 440, 15)};
  const SensorSettings sensor;  // L_s 150, L_w 3.2, L_c 0.9
  const std::vector<Coverage> front_only = SensorCoverage(scene[0], scene, sensor, kL, 1.0);
  EXPECT_EQ(front_only.size(), 2u);
  const std::vector<Coverage> covers = SensorCoverage(scene[0], scene, sensor, kL, 1.0, true);
  ASSERT_EQ(covers.size(), 4u);
  EXPECT_NE(Find(covers, 0, 440, 500), nullptr);  // own lane back to the follower
  // Other lane: R_v = min(60 x 3.2 / 0.9, 150) = 150.
  EXPECT_NE(Find(covers, 1, 350, 500), nullptr);
  // A close follower hides most of the other lane: |z_f| = 20 gives R_v = 71.1 m.
  const Scene close = {scene[0], Veh("f", kForward, 480, 15)};
  const std::vector<Coverage> near = SensorCoverage(close[0], close, sensor, kL, 1.0, true);
  EXPECT_NE(Find(near, 1, 500 - 20 * 3.2 / 0.9, 500), nullptr);
  // No follower within L_s: both rear covers are L_s long. A backward CAV covers towards +x.
  const Scene alone = {Veh("b", kBackward, 500, 15, false, true)};
  const std::vector<Coverage> back = SensorCoverage(alone[0], alone, sensor, kL, 1.0, true);
  EXPECT_NE(Find(back, 1, 500, 650), nullptr);
  EXPECT_NE(Find(back, 0, 500, 650), nullptr);
}

TEST(RearCover, ACoverEndsAtTheFirstVehicleTheSensorDoesNotReport) {
  // No leader: L_v = L_s = 150 m of the other lane. Six oncoming vehicles 20 m apart from 40 m
  // on; the observed set reports at most five, the nearest first: the sixth, at 140-145 m, is
  // seen and not reported, so the cover ends at its near end.
  Scene scene = {Veh("cav", kForward, 100, 15, false, true)};
  for (int k = 0; k < 6; ++k) {
    std::string id = "o";  // appended, not "o" + text: GCC 12's false -Wrestrict on that operator+
    id += std::to_string(k);
    scene.push_back(Veh(id, kBackward, 140 + 20 * k, 10));
  }
  const SensorSettings sensor;
  const std::vector<Coverage> covers = SensorCoverage(scene[0], scene, sensor, kL, 0.0);
  EXPECT_NE(Find(covers, 1, 100, 240), nullptr);
  SensorSettings more = sensor;
  more.max_observed = 7;
  EXPECT_NE(Find(SensorCoverage(scene[0], scene, more, kL, 0.0), 1, 100, 250), nullptr);
}

TEST(ChainOfCovers, KnownBodiesBridgeAndHolesStopIt) {
  const VehicleState ego = Veh("ego", kForward, 100, 10);
  const std::vector<Coverage> covers = {{1, 100, 224, 5.0}, {1, 230, 300, 5.0}};
  // A hole at 224-230: the sight ends at 224.
  EXPECT_DOUBLE_EQ(OncomingSight(ego, covers, {}, kL, 5.0, 20.0), 124.0);
  // A known oncoming vehicle whose body spans 223-228 bridges the hole up to 228 only.
  const Track hdv = testing::TrackOf(Veh("hdv", kBackward, 223, 10), 5.0);
  EXPECT_DOUBLE_EQ(OncomingSight(ego, covers, {hdv}, kL, 5.0, 20.0), 124.0 + 4.0);
  // One spanning 226-231 closes it: the chain goes on to 300.
  const Track wide = testing::TrackOf(Veh("hdv", kBackward, 226, 10), 5.0);
  EXPECT_DOUBLE_EQ(OncomingSight(ego, covers, {hdv, wide}, kL, 5.0, 20.0), 200.0);
  // Vehicles in the other physical lane do not count.
  const Track own_lane = testing::TrackOf(Veh("own", kForward, 229, 10), 5.0);
  EXPECT_DOUBLE_EQ(OncomingSight(ego, covers, {hdv, own_lane}, kL, 5.0, 20.0), 128.0);
}

TEST(ChainOfCovers, OldCoversShrinkAtTheirFarEndAndTheRoadEndStopsIt) {
  const VehicleState ego = Veh("ego", kForward, 1700, 10);
  // A rear cover seen 2 s ago reaches 1990: shortened by 40 m, the chain ends at 1950.
  std::vector<Coverage> covers = {{1, 1700, 1824, 5.0}, {1, 1800, 1990, 3.0}};
  EXPECT_DOUBLE_EQ(OncomingSight(ego, covers, {}, kL, 5.0, 20.0), 250.0);
  // Fresh and past the road end: the sight ends at the road end.
  covers[1] = {1, 1800, 2150, 5.0};
  EXPECT_DOUBLE_EQ(OncomingSight(ego, covers, {}, kL, 5.0, 20.0), 300.0);
}

// The scene of the cooperative tests: the ego CAV 35 m behind a slow HDV (L_v = 124.4 m), an
// oncoming CAV at 300 m, and behind it an oncoming HDV at `hdv_x`.
Scene OncomingCavScene(double hdv_x) {
  return {Veh("ego", kForward, 100, 10, false, true), Veh("lead", kForward, 135, 10),
          Veh("onc", kBackward, 300, 15, false, true), Veh("far", kBackward, hdv_x, 10)};
}

double CooperativeSight(const Scene& scene, bool rear) {
  CavSettings cav;
  cav.mode = Mode::kCooperative;
  cav.rear_covers = rear;
  Perception perception(cav, kL, 3.2, 0.5, 1);
  perception.Sense(10.0, scene);
  return perception.Know(scene[0], 10.0).oncoming_sight;
}

TEST(CooperativeSight, AnOncomingCavsRearCoverExtendsTheChainToItsFollower) {
  // Own cover 100-224.4, the oncoming CAV's forward cover 150-300, its body 300-305; its
  // follower (front at 420, sensed: |z_f| = 120 <= L_s) makes the rear cover 300-420, and the
  // follower's body (shared as a track) 420-425.
  const Scene scene = OncomingCavScene(420);
  EXPECT_NEAR(CooperativeSight(scene, false), 205.0, 1e-9);
  EXPECT_NEAR(CooperativeSight(scene, true), 325.0, 1e-9);
  // Single mode knows nothing of the oncoming CAV's covers.
  CavSettings single;
  single.mode = Mode::kSingle;
  Perception alone(single, kL, 3.2, 0.5, 1);
  alone.Sense(10.0, scene);
  EXPECT_NEAR(alone.Know(scene[0], 10.0).oncoming_sight, 35 * 3.2 / 0.9, 1e-9);
}

TEST(CooperativeSight, AnHdvBeyondTheRearRangeStaysUnknown) {
  // The HDV at 500 is 200 m behind the oncoming CAV, beyond L_s: the rear cover ends at 450
  // and the sight with it, short of the hidden HDV.
  const Scene scene = OncomingCavScene(500);
  const double sight = CooperativeSight(scene, true);
  EXPECT_NEAR(sight, 350.0, 1e-9);
  EXPECT_LT(100 + sight, 500.0);
}

// The pass problem of the ego of OncomingCavScene(hdv_x) as the closed loop builds it.
struct PassScene {
  Situation situation;
  OwnLaneProblems problems;
};

PassScene BuildPass(const Scene& scene, bool rear, bool behind_known, double onc_speed = 15) {
  CavSettings cav;
  cav.mode = Mode::kCooperative;
  cav.rear_covers = rear;
  cav.unseen_behind_known = behind_known;
  Scene moved = scene;
  moved[2].speed = onc_speed;
  Perception perception(cav, kL, 3.2, 0.5, 1);
  perception.Sense(10.0, moved);
  Perception::Knowledge k = perception.Know(moved[0], 10.0);
  ControlSettings control;
  control.selection.oncoming_leaders = 4;
  PassScene out;
  Situation& s = out.situation;
  s.ego = moved[0];
  s.frame = Frame{kForward, kL};
  s.oncoming_sight = k.oncoming_sight;
  s.selected = SelectVehicles(s.frame, s.frame.S(s.ego.x), k.tracks, control.selection);
  s.instance = BuildInstance(s.ego, s.frame, s.selected, control, cav.accel_horizon);
  out.problems = OwnLaneProblemsOf(s, control, cav);
  return out;
}

const formulation::Vehicle& Unseen(const formulation::Instance& in) {
  auto it = std::find_if(in.vehicles.begin(), in.vehicles.end(),
                         [](const formulation::Vehicle& v) { return v.id == kUnseenId; });
  EXPECT_NE(it, in.vehicles.end());
  return *it;
}

TEST(UnseenBehindKnown, TheUnseenVehicleFollowsTheFarthestKnownOncomingVehicleWithinTheSight) {
  const PassScene p = BuildPass(OncomingCavScene(420), true, true);
  ASSERT_TRUE(p.problems.pass.has_value());
  const formulation::Instance& pass = *p.problems.pass;
  const formulation::Vehicle* bound = UnseenBound(p.situation, pass);
  ASSERT_NE(bound, nullptr);
  EXPECT_EQ(bound->id, "far");
  const formulation::Vehicle& unseen = Unseen(pass);
  // The near end is max(s0 + sight - v̄ Ts j, ŝ_far(j)); KeepHeadOnTime lengthens the body
  // towards the ego (its far end ŝ stays).
  for (int j = 0; j <= pass.horizon; ++j) {
    const double near = std::max(pass.ego.s + p.situation.oncoming_sight - 20.0 * pass.dt * j, bound->s[j]);
    EXPECT_NEAR(unseen.s[j], near + kWallLength, 1e-9) << "step " << j;
  }
  // Without the rule, a sight that ends at a known vehicle's far end has no unseen vehicle (that
  // vehicle is the nearest threat); one that ends elsewhere has it coming at v̄ from there.
  const PassScene old = BuildPass(OncomingCavScene(420), true, false);
  for (const formulation::Vehicle& v : old.problems.pass->vehicles) EXPECT_NE(v.id, kUnseenId);
  const PassScene q = BuildPass(OncomingCavScene(500), true, false);
  const formulation::Vehicle& free = Unseen(*q.problems.pass);
  for (int j = 0; j <= pass.horizon; ++j)
    EXPECT_NEAR(free.s[j], pass.ego.s + q.situation.oncoming_sight + kWallLength - 20.0 * pass.dt * j, 1e-9);
}

// The ego at 10 m/s 35 m behind a 10 m/s HDV; an oncoming HDV at 8 m/s whose far end is
// `far_end` m ahead; the sight ends 20 m behind it (a cover beyond it).
Situation SlowOncomingScene(double far_end) {
  Situation s;
  s.ego = Veh("ego", kForward, 100, 10, false, true);
  s.frame = Frame{kForward, kL};
  s.oncoming_sight = far_end + 20;
  const VehicleState lead = Veh("lead", kForward, 135, 10);
  const VehicleState hdv = Veh("hdv", kBackward, 100 + far_end - 5, 8);
  s.selected = SelectVehicles(s.frame, 100, {testing::TrackOf(lead, 0), testing::TrackOf(hdv, 0)});
  ControlSettings control;
  control.selection.oncoming_leaders = 4;
  s.instance = BuildInstance(s.ego, s.frame, s.selected, control, 4);
  return s;
}

TEST(UnseenBehindKnown, ASlowKnownOncomingVehicleLeavesRoomForAPassThatTheUnboundedModelForbids) {
  std::unique_ptr<solvers::Backend> bnb = solvers::Create("bnb");
  CavSettings held, free;
  free.unseen_behind_known = false;
  ControlSettings control;
  control.selection.oncoming_leaders = 4;
  const Situation s = SlowOncomingScene(kFarEnd);
  const OwnLaneProblems a = OwnLaneProblemsOf(s, control, held);
  const OwnLaneProblems b = OwnLaneProblemsOf(s, control, free);
  ASSERT_TRUE(a.pass && b.pass);
  const solvers::Solution with_bound = bnb->Solve(*a.pass);
  const solvers::Solution without = bnb->Solve(*b.pass);
  ASSERT_TRUE(solvers::HasPlan(with_bound.status)) << with_bound.BriefReport();
  EXPECT_TRUE(formulation::CheckFeasibility(*a.pass, with_bound.plan).feasible);
  EXPECT_EQ(*std::max_element(with_bound.plan.lane.begin(), with_bound.plan.lane.end()), formulation::kOncomingLane);
  EXPECT_EQ(without.status, solvers::Status::kInfeasible) << without.BriefReport();
}


TEST(PassOutcome, EachDecisionSaysWhatHappenedToThePass) {
  ControlSettings control;
  control.selection.oncoming_leaders = 4;
  CavSettings held, free;
  free.unseen_behind_known = false;
  auto decide = [&](const Situation& s, const CavSettings& cav) {
    Controller controller(solvers::Create("bnb"), control, cav);
    return controller.Decide("ego", s).pass;
  };
  const Situation s = SlowOncomingScene(kFarEnd);
  const PassOutcome with_bound = decide(s, held);
  EXPECT_TRUE(with_bound == PassOutcome::kApplied || with_bound == PassOutcome::kNotChosen);
  EXPECT_EQ(decide(s, free), PassOutcome::kInfeasible);
  // An opposite-direction vehicle ahead in the own lane (an overtaker coming): no pass problem.
  Situation yield = s;
  const VehicleState overtaker = Veh("onc", kBackward, 295, 15, true);  // in the ego's lane, 195 m ahead
  yield.selected = SelectVehicles(yield.frame, 100, {yield.selected[0].track, yield.selected[1].track,
                                                     testing::TrackOf(overtaker, 0)}, control.selection);
  yield.instance = BuildInstance(yield.ego, yield.frame, yield.selected, control, 4);
  EXPECT_EQ(decide(yield, held), PassOutcome::kYield);
  // A leader at the speed limit holds nobody back.
  Situation fast = s;
  fast.selected[0].track.state.speed = 20;
  EXPECT_EQ(decide(fast, held), PassOutcome::kNoSlowerLeader);
  // In the oncoming lane the pass is under way.
  Situation out = s;
  out.ego.opposite = true;
  out.selected = SelectVehicles(out.frame, 100, {s.selected[0].track, s.selected[1].track}, control.selection);
  out.instance = BuildInstance(out.ego, out.frame, out.selected, control, 4);
  EXPECT_EQ(decide(out, held), PassOutcome::kInOncomingLane);
}

TEST(UnseenBehindKnown, AVehicleBeyondAHoleDoesNotHoldTheUnseenOne) {
  // Sight 124.4 (own cover only: single mode), the oncoming HDV known at 300 lies beyond it.
  Situation s;
  s.ego = Veh("ego", kForward, 100, 10, false, true);
  s.frame = Frame{kForward, kL};
  s.oncoming_sight = 124.4;
  const VehicleState hdv = Veh("hdv", kBackward, 300, 10);
  s.selected = SelectVehicles(s.frame, 100, {testing::TrackOf(hdv, 0)});
  s.instance = BuildInstance(s.ego, s.frame, s.selected, ControlSettings{}, 4);
  EXPECT_EQ(UnseenBound(s, s.instance), nullptr);
  // Within the sight it holds it.
  s.oncoming_sight = 210;
  ASSERT_NE(UnseenBound(s, s.instance), nullptr);
  EXPECT_EQ(UnseenBound(s, s.instance)->id, "hdv");
}


TEST(RememberedCovers, KeepOnlyTheEmptyPartsAndFollowTheVehicleThatBoundedThem) {
  // A cover 100-400 of lane 1 with an oncoming HDV at 200-205: two empty parts, bounded by it.
  const Track hdv = testing::TrackOf(Veh("hdv", kBackward, 200, 10), 0.0);
  const std::vector<Coverage> parts = WithoutBodies({{1, 100, 400, 0.0}}, {hdv});
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_DOUBLE_EQ(parts[0].to_x, 200);
  EXPECT_EQ(parts[0].to_id, "hdv");
  EXPECT_DOUBLE_EQ(parts[1].from_x, 205);
  EXPECT_EQ(parts[1].from_id, "hdv");
  const VehicleState ego = Veh("ego", kForward, 100, 10);
  // 2 s later, aged by 2 x 12 m at their far ends: 100-176 and 205-376. The HDV, known at
  // 180-185 (it came 20 m nearer), left 185-205 behind it: the far part reaches it. The near
  // part's far end reaches it only in lane order (nothing but the HDV could enter it from there).
  const Track moved = testing::TrackOf(Veh("hdv", kBackward, 180, 10), 2.0);
  EXPECT_DOUBLE_EQ(OncomingSight(ego, parts, {moved}, kL, 2.0, 12.0, true), 276.0);
  EXPECT_DOUBLE_EQ(OncomingSight(ego, parts, {moved}, kL, 2.0, 12.0, false), 76.0);
  // Forgotten, the HDV may be anywhere it could have got to: the chain ends at the aged near part.
  EXPECT_DOUBLE_EQ(OncomingSight(ego, parts, {}, kL, 2.0, 12.0, true), 76.0);
}


TEST(RememberedCovers, InTheOwnLaneAPartIsEnteredFromBehind) {
  // The own lane of a forward ego is physical lane 0. A part 150-300 remembered 2 s ago, bounded
  // behind by the ego's leader (front at 150 then) and ahead by a vehicle whose rear was at 300.
  const VehicleState ego = Veh("ego", kForward, 100, 10);
  const Coverage part{0, 150, 300, 3.0, "lead", "ahead"};
  const Track lead = testing::TrackOf(Veh("lead", kForward, 170, 10), 5.0);    // body 165-170 now
  const Track ahead = testing::TrackOf(Veh("ahead", kForward, 330, 10), 5.0);  // body 325-330
  const std::vector<Coverage> own = {{0, 100, 170, 5.0}, part};  // the ego's own cover reaches its leader's front
  // In lane order the part starts at the leader's front now (170) and reaches the rear of the
  // vehicle ahead (325), then its body: the chain 100-330.
  EXPECT_DOUBLE_EQ(LaneSight(ego, 0, own, {lead, ahead}, kL, 5.0, 20.0, true), 230.0);
  // Without lane order the part is aged at its near end: 150 + 40 = 190 > 170, a hole.
  EXPECT_DOUBLE_EQ(LaneSight(ego, 0, own, {lead, ahead}, kL, 5.0, 20.0, false), 70.0);
}

TEST(Relay, ForwardsOneHopFurtherWithoutNestingAndNeverBackToItsSender) {
  Message a;
  a.sender = "a";
  Message b;
  b.sender = "b";
  b.hops = 1;
  const std::vector<Message> relayed = ToRelay({a, b}, 1);
  ASSERT_EQ(relayed.size(), 1u);  // b has travelled its hop already
  EXPECT_EQ(relayed[0].sender, "a");
  EXPECT_EQ(relayed[0].hops, 1);
  Message c;
  c.sender = "c";
  c.relayed = relayed;
  Message own;
  own.sender = "ego";
  c.relayed.push_back(own);
  const std::vector<Message> flat = Flatten({c}, "ego");
  ASSERT_EQ(flat.size(), 2u);
  EXPECT_EQ(flat[0].sender, "c");
  EXPECT_TRUE(flat[0].relayed.empty());
  EXPECT_EQ(flat[1].sender, "a");
}

TEST(Relay, EveryCavIsKnownWithinTheChainOfRangesOfRelayingSenders) {
  const VehicleState ego = Veh("ego", kForward, 100, 10);
  // Alone: its own range, 300 m.
  EXPECT_DOUBLE_EQ(CavKnownReach(ego, {}, 300, 20, 0.5, kL), 300.0);
  // A sender 250 m ahead that relayed last period: its window 250 +- (300 - 2 x 20 x 0.5) = 280.
  Message r;
  r.sender = "r";
  r.sender_x = 350;
  r.relays_last_period = true;
  EXPECT_DOUBLE_EQ(CavKnownReach(ego, {r}, 300, 20, 0.5, kL), 530.0);
  // One that did not relay (it just entered the road) says nothing of its neighbours.
  r.relays_last_period = false;
  EXPECT_DOUBLE_EQ(CavKnownReach(ego, {r}, 300, 20, 0.5, kL), 300.0);
  // The road end caps it: CAVs enter there unknown.
  r.relays_last_period = true;
  r.sender_x = 1900;
  const VehicleState late = Veh("late", kForward, 1700, 10);
  EXPECT_DOUBLE_EQ(CavKnownReach(late, {r}, 300, 20, 0.5, kL), 300.0);
}

TEST(CooperativeSight, RelayedCoversReachBeyondTheCommunicationRange) {
  // A chain of CAVs 250 m apart on a road with a 300 m V2V range: the ego hears only the first;
  // the second's covers reach it relayed one period later.
  CavSettings cav;
  cav.mode = Mode::kCooperative;
  cav.comm_range = 260;
  const Scene scene = {Veh("ego", kForward, 100, 10, false, true), Veh("lead", kForward, 135, 10),
                       Veh("c1", kForward, 350, 10, false, true), Veh("l1", kForward, 385, 10),
                       Veh("c2", kForward, 600, 10, false, true), Veh("l2", kForward, 635, 10)};
  auto sight = [&](int hops) {
    cav.relay_hops = hops;
    Perception p(cav, kL, 3.2, 0.5, 1);
    for (double t : {10.0, 10.5}) {
      p.Sense(t, scene);
      for (const VehicleState& v : scene)
        if (v.cav) p.Know(v, t);
    }
    return p.Know(scene[0], 10.5).oncoming_sight;
  };
  // Each CAV covers L_v = 35 x 3.2 / 0.9 = 124.4 m of the other lane ahead and L_s = 150 m
  // behind: 100-224.4, 200-474.4, 450-724.4. The relayed covers are a period old: 10 m shorter
  // at their far end (unseen speed 20 m/s).
  const double lv = 35 * 3.2 / 0.9;
  EXPECT_NEAR(sight(0), 250 + lv, 1e-6);
  EXPECT_NEAR(sight(1), 500 + lv - 10, 1e-6);
}

}  // namespace
}  // namespace overtake::control
