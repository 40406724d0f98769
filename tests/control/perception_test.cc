// Occlusion, frames, V2V merging, prediction and selection on hand-made scenes.
#include <gtest/gtest.h>

#include <algorithm>

#include "control/coverage.h"
#include "control/perception.h"
#include "control/prediction.h"
#include "control/selection.h"
#include "control/sensing.h"
#include "control/v2v.h"
#include "tests/control/scene_builders.h"

namespace overtake::control {
namespace {

using testing::TrackOf;
using testing::Veh;
constexpr double kL = 2000.0;

std::vector<std::string> Ids(const Scene& scene, const std::vector<int>& idx) {
  std::vector<std::string> out;
  for (int i : idx) out.push_back(scene[i].id);
  return out;
}

TEST(Frame, ForwardAndBackwardCoordinates) {
  const Frame fwd{kForward, kL}, bwd{kBackward, kL};
  EXPECT_DOUBLE_EQ(fwd.S(300), 300);
  EXPECT_DOUBLE_EQ(bwd.S(300), 1700);
  const VehicleState oncoming = Veh("o", kBackward, 500, 10);
  // An oncoming vehicle's front faces the ego: its far end is S(x) + length.
  EXPECT_DOUBLE_EQ(fwd.Reference(oncoming), 505);
  EXPECT_EQ(fwd.Lane(oncoming), 1);
  EXPECT_EQ(bwd.Lane(oncoming), 0);
  EXPECT_DOUBLE_EQ(fwd.Velocity(oncoming), -10);
  // A forward vehicle overtaking drives in the backward lane: lane 1 for both frames' views.
  const VehicleState overtaking = Veh("p", kForward, 400, 15, true);
  EXPECT_EQ(fwd.Lane(overtaking), 1);
  EXPECT_EQ(bwd.Lane(overtaking), 0);
}

TEST(Occlusion, LeaderLimitsBothRanges) {
  SensorSettings s;  // L_s 150, L_w 3.2, L_c 0.9
  const VehicleState ego = Veh("e", kForward, 100, 15, false, true);
  Scene scene = {ego, Veh("lead", kForward, 120, 10), Veh("hidden", kForward, 160, 10),
                 Veh("onc_near", kBackward, 150, 10), Veh("onc_far", kBackward, 190, 10),
                 Veh("follow", kForward, 80, 10), Veh("follow2", kForward, 60, 10)};
  const Visibility vis = ComputeVisibility(ego, scene, s, kL);
  EXPECT_DOUBLE_EQ(vis.leader_range, 20.0);                // L_d = z of the leader
  EXPECT_NEAR(vis.adjacent_range, 20.0 * 3.2 / 0.9, 1e-9);  // L_v = L_d L_w / L_c = 71.1
  // onc_near: z = 150 + 5 - 100 = 55 <= 71.1 (seen); onc_far: z = 95 (occluded).
  EXPECT_EQ(Ids(scene, ObservedSet(ego, scene, s, kL)), (std::vector<std::string>{"lead", "follow", "onc_near"}));
}

TEST(Occlusion, NoLeaderSeesSensorRange) {
  SensorSettings s;
  const VehicleState ego = Veh("e", kForward, 100, 15, false, true);
  Scene scene = {ego, Veh("onc", kBackward, 240, 10), Veh("onc_out", kBackward, 260, 10)};
  const Visibility vis = ComputeVisibility(ego, scene, s, kL);
  EXPECT_DOUBLE_EQ(vis.leader_range, 150.0);
  EXPECT_DOUBLE_EQ(vis.adjacent_range, 150.0);  // capped at L_s
  EXPECT_EQ(Ids(scene, ObservedSet(ego, scene, s, kL)), (std::vector<std::string>{"onc"}));
}

TEST(Occlusion, InOncomingLaneTheOncomingLaneIsCurrent) {
  SensorSettings s;
  // Ego overtaking: in the backward lane. The oncoming vehicle is its current-lane leader.
  const VehicleState ego = Veh("e", kForward, 100, 18, true, true);
  Scene scene = {ego, Veh("onc", kBackward, 200, 10), Veh("passed", kForward, 95, 8),
                 Veh("slow", kForward, 130, 8)};
  const Visibility vis = ComputeVisibility(ego, scene, s, kL);
  EXPECT_DOUBLE_EQ(vis.leader_range, 105.0);
  // The just-passed vehicle is the adjacent-lane follower (beyond the paper, on by default).
  EXPECT_EQ(Ids(scene, ObservedSet(ego, scene, s, kL)), (std::vector<std::string>{"onc", "passed", "slow"}));
  s.adjacent_follower = false;
  EXPECT_EQ(Ids(scene, ObservedSet(ego, scene, s, kL)), (std::vector<std::string>{"onc", "slow"}));
}

TEST(Occlusion, AtMostFive) {
  SensorSettings s;
  const VehicleState ego = Veh("e", kForward, 100, 15, false, true);
  Scene scene = {ego, Veh("f", kForward, 70, 10)};
  for (int i = 0; i < 6; ++i) scene.push_back(Veh("o" + std::to_string(i), kBackward, 110 + 10 * i, 10));
  const auto ids = Ids(scene, ObservedSet(ego, scene, s, kL));
  EXPECT_EQ(ids, (std::vector<std::string>{"f", "o0", "o1", "o2", "o3"}));
}

TEST(Prediction, RegressionSlopeIsPerStep) {
  EXPECT_DOUBLE_EQ(RegressionSlope({}), 0.0);
  EXPECT_DOUBLE_EQ(RegressionSlope({5.0}), 0.0);
  EXPECT_NEAR(RegressionSlope({10, 11, 12, 13}), 1.0, 1e-12);
  EXPECT_NEAR(RegressionSlope({10, 12, 11, 13}), 0.8, 1e-12);
}

TEST(Prediction, SlopeForHaStepsThenConstantClamped) {
  const std::vector<double> v = PredictSpeeds({8, 9, 10}, 10, 20, 6, 3);
  EXPECT_EQ(v, (std::vector<double>{10, 11, 12, 13, 13, 13, 13}));
  const std::vector<double> capped = PredictSpeeds({15, 17, 19}, 19, 20, 4, 4);
  EXPECT_EQ(capped, (std::vector<double>{19, 20, 20, 20, 20}));
  const std::vector<double> stop = PredictSpeeds({6, 3, 0.5}, 0.5, 20, 3, 3);
  EXPECT_EQ(stop, (std::vector<double>{0.5, 0, 0, 0}));
}

TEST(Prediction, TrapezoidPositionsBothDirections) {
  const std::vector<double> v = {10, 12, 12};
  EXPECT_EQ(PredictPositions(100, 1, v, 0.5), (std::vector<double>{100, 105.5, 111.5}));
  EXPECT_EQ(PredictPositions(100, -1, v, 0.5), (std::vector<double>{100, 94.5, 88.5}));
}

TEST(V2V, MergeOwnWinsAtEqualTimeNewestOtherwise) {
  const Track own = TrackOf(Veh("h1", kForward, 300, 10), 5.0);
  Message m;
  m.sender = "c2";
  m.time = 5.0;
  m.tracks = {TrackOf(Veh("h1", kForward, 302, 11), 5.0), TrackOf(Veh("h2", kBackward, 600, 12), 5.0),
              TrackOf(Veh("ego", kForward, 1, 1), 5.0)};
  const std::vector<Track> known = MergeKnown("ego", {own}, {m}, 5.0);
  ASSERT_EQ(known.size(), 2u);
  EXPECT_EQ(known[0].state.id, "h1");
  EXPECT_DOUBLE_EQ(known[0].state.x, 300);  // own observation wins the conflict
  EXPECT_EQ(known[1].state.id, "h2");
  // A remembered own track (older) loses to a fresher V2V observation.
  const Track old = TrackOf(Veh("h1", kForward, 290, 10), 4.0);
  EXPECT_DOUBLE_EQ(MergeKnown("ego", {old}, {m}, 5.0)[0].state.x, 302);
}

TEST(V2V, DelayedTracksAreAgedAlongTheirDirection) {
  const Track fwd = TrackOf(Veh("a", kForward, 100, 10), 4.0);
  const Track bwd = TrackOf(Veh("b", kBackward, 100, 10), 4.0);
  EXPECT_DOUBLE_EQ(AgedTo(fwd, 5.0).state.x, 110);
  EXPECT_DOUBLE_EQ(AgedTo(bwd, 5.0).state.x, 90);
}

TEST(V2V, OppositeDirectionSenderTracksInOwnFrame) {
  // A backward CAV at x = 700 shares an HDV (backward, x = 650) it follows; for a forward ego
  // at x = 400 that HDV is an oncoming vehicle at s = 650 + 5, lane 1, moving at -10.
  Message m;
  m.sender = "cav.ba";
  m.time = 3.0;
  m.sender_x = 700;
  m.tracks = {TrackOf(Veh("hdv", kBackward, 650, 10), 3.0), TrackOf(Veh("cav.ba", kBackward, 700, 18, false, true), 3.0)};
  const Frame frame{kForward, kL};
  const std::vector<Selected> sel = SelectVehicles(frame, 400, MergeKnown("ego", {}, {m}, 3.0));
  ASSERT_EQ(sel.size(), 2u);
  EXPECT_EQ(sel[0].track.state.id, "hdv");
  EXPECT_EQ(sel[0].lane, 1);
  EXPECT_DOUBLE_EQ(sel[0].s0, 655);
  EXPECT_DOUBLE_EQ(frame.Velocity(sel[0].track.state), -10);
}

TEST(V2V, ChannelRangeDelayAndLoss) {
  ChannelSettings cs;
  cs.range = 300;
  Channel ch(cs, 1);
  Message a{"a", 0.0, 100, {}}, b{"b", 0.0, 500, {}};
  ch.Broadcast({a, b});
  auto got = ch.Deliver("c", 350);  // a at 250 m, b at 150 m
  EXPECT_EQ(got.size(), 2u);
  EXPECT_EQ(ch.Deliver("c", 900).size(), 0u);
  EXPECT_EQ(ch.Deliver("a", 100).size(), 0u);  // b is 400 m away; own message not delivered

  cs.delay_periods = 1;
  Channel late(cs, 1);
  late.Broadcast({a});
  EXPECT_EQ(late.Deliver("c", 100).size(), 0u);
  late.Broadcast({});
  EXPECT_EQ(late.Deliver("c", 100).size(), 1u);

  cs.delay_periods = 0;
  cs.loss = 1.0;
  Channel lossy(cs, 1);
  lossy.Broadcast({a});
  EXPECT_EQ(lossy.Deliver("c", 100).size(), 0u);
}

TEST(Selection, UpToThreeOneTwoOne) {
  const Frame frame{kForward, kL};
  std::vector<Track> known;
  for (int i = 1; i <= 5; ++i) known.push_back(TrackOf(Veh("own" + std::to_string(i), kForward, 100 + 20 * i, 10), 0));
  known.push_back(TrackOf(Veh("ownback1", kForward, 80, 10), 0));
  known.push_back(TrackOf(Veh("ownback2", kForward, 60, 10), 0));
  for (int i = 1; i <= 3; ++i) known.push_back(TrackOf(Veh("onc" + std::to_string(i), kBackward, 100 + 50 * i, 10), 0));
  known.push_back(TrackOf(Veh("oncback", kBackward, 70, 10), 0));
  known.push_back(TrackOf(Veh("oncback2", kBackward, 40, 10), 0));
  std::vector<std::string> ids;
  for (const Selected& s : SelectVehicles(frame, 100, known)) ids.push_back(s.track.state.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"own1", "own2", "own3", "ownback1", "onc1", "onc2", "oncback"}));
}

TEST(Selection, OriginalLaneIsDirectionWhileOvertaking) {
  // Ego (forward) is in the oncoming lane; the slow forward HDV it passes is still lane 0,
  // a forward CAV also overtaking ahead of it is lane 1.
  const Frame frame{kForward, kL};
  std::vector<Track> known = {TrackOf(Veh("slow", kForward, 105, 8), 0),
                              TrackOf(Veh("other", kForward, 140, 18, true, true), 0)};
  const auto sel = SelectVehicles(frame, 100, known);
  ASSERT_EQ(sel.size(), 2u);
  EXPECT_EQ(sel[0].track.state.id, "slow");
  EXPECT_EQ(sel[0].lane, 0);
  EXPECT_EQ(sel[1].lane, 1);
}

TEST(Intent, LaneChangeCommandedEarlierInThePeriodIsSeen) {
  std::vector<Track> known = {TrackOf(Veh("lead", kForward, 200, 10, false, true), 0)};
  ApplyIntents(known, {{"lead", true}});
  EXPECT_TRUE(known[0].state.opposite);
  Scene scene = {Veh("a", kForward, 100, 10, false, true), Veh("b", kBackward, 1500, 10, false, true),
                 Veh("h", kForward, 900, 10), Veh("c", kForward, 300, 10, false, true)};
  // Own-frame positions: a 100, b 500, c 300.
  EXPECT_EQ(DecisionOrder(scene, kL), (std::vector<int>{1, 3, 0}));
}

}  // namespace
}  // namespace overtake::control

namespace overtake::control {
namespace {

TEST(Coverage, SightIsTheCoveredStretchWithoutAHoleUpToTheRoadEnd) {
  const VehicleState ego = testing::Veh("ego", kForward, 100, 10);
  // The oncoming lane of a forward CAV is physical lane 1.
  std::vector<Coverage> covers = {{1, 100, 160, 5.0}, {1, 150, 300, 5.0}, {1, 320, 400, 5.0}, {0, 100, 900, 5.0}};
  EXPECT_DOUBLE_EQ(OncomingSight(ego, covers, {}, 2000, 5.0, 20.0), 200.0);  // hole at 300-320
  // A cover seen 1 s ago is shortened by 20 m at its far end.
  covers[1].time = 4.0;
  EXPECT_DOUBLE_EQ(OncomingSight(ego, covers, {}, 2000, 5.0, 20.0), 180.0);
  // Covered to beyond the road end: the sight ends at the road end, where vehicles enter.
  EXPECT_DOUBLE_EQ(OncomingSight(ego, {{1, 100, 2100, 5.0}}, {}, 2000, 5.0, 20.0), 1900.0);
  // A backward CAV looks towards x = 0 in physical lane 0.
  const VehicleState back = testing::Veh("b", kBackward, 500, 10);
  EXPECT_DOUBLE_EQ(OncomingSight(back, {{0, 350, 500, 5.0}}, {}, 2000, 5.0, 20.0), 150.0);
}

}  // namespace
}  // namespace overtake::control
