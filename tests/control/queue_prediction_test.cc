// Queue-consistent prediction (control.queue_prediction, queue_prediction.h): no vehicle is
// predicted through the one ahead of it in its lane, in either lane and direction, and the
// cap carries down a queue; without the rule the regression drives a fast follower through.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "control/instance_builder.h"
#include "control/queue_prediction.h"
#include "control/selection.h"
#include "tests/control/scene_builders.h"

namespace overtake::control {
namespace {

using testing::TrackOf;
using testing::Veh;

constexpr double kGap = 2.5;  // SafetyModel::min_gap (SUMO's minGap)

// The ego at x = 100 driving forward, its vehicles selected from `known` (their memories: one
// sample each, so constant-speed regressions).
formulation::Instance Build(const std::vector<VehicleState>& known, bool queue_prediction,
                            std::vector<Selected>* selected_out = nullptr) {
  const VehicleState ego = Veh("ego", kForward, 100, 15, false, true);
  const Frame frame{kForward, 2000};
  std::vector<Track> tracks;
  for (const VehicleState& v : known) tracks.push_back(TrackOf(v, 0));
  SelectionLimits limits;
  limits.own_leaders = 4;
  limits.oncoming_leaders = 4;
  const std::vector<Selected> selected = SelectVehicles(frame, frame.S(ego.x), tracks, limits);
  if (selected_out) *selected_out = selected;
  ControlSettings k;
  k.queue_prediction = queue_prediction;
  return BuildInstance(ego, frame, selected, k, 4);
}

const formulation::Vehicle& Row(const formulation::Instance& in, const std::string& id) {
  for (const formulation::Vehicle& v : in.vehicles)
    if (v.id == id) return v;
  ADD_FAILURE() << "no row " << id;
  return in.vehicles.front();
}

// A CAV at 19.6 m/s 100 m behind a vehicle at 8.7 m/s (the pass that aimed at the gap in front
// of the fast one, measured in the closed loop): at constant speed it would be 8 m past the
// slow one's front at H = 20.
TEST(QueuePrediction, AFastFollowerClosesUpBehindItsSlowLeaderAndTakesItsSpeed) {
  const std::vector<VehicleState> known = {Veh("fast", kForward, 200, 19.6), Veh("slow", kForward, 300, 8.7)};
  const formulation::Instance off = Build(known, false);
  EXPECT_GT(Row(off, "fast").s.back(), Row(off, "slow").s.back());  // the regression alone: through it
  const formulation::Instance on = Build(known, true);
  const formulation::Vehicle& fast = Row(on, "fast");
  const formulation::Vehicle& slow = Row(on, "slow");
  EXPECT_EQ(slow.s, Row(off, "slow").s);  // the front of the queue is never moved
  bool capped = false;
  for (int j = 1; j <= on.horizon; ++j) {
    EXPECT_LE(fast.s[j], slow.s[j] - slow.length - kGap + 1e-9) << "step " << j;
    EXPECT_LE(fast.s[j], Row(off, "fast").s[j] + 1e-9) << "step " << j;  // only ever held back
    EXPECT_GE(fast.s[j], fast.s[j - 1]) << "step " << j;                  // never backs up
    if (fast.s[j] < Row(off, "fast").s[j] - 1e-9) {
      capped = true;
      EXPECT_DOUBLE_EQ(fast.v[j], slow.v[j]) << "step " << j;
    }
  }
  EXPECT_TRUE(capped);
  EXPECT_DOUBLE_EQ(fast.s[1], Row(off, "fast").s[1]);  // far apart at first: the regression stands
}

TEST(QueuePrediction, TheCapCarriesDownAQueueOfThree) {
  const std::vector<VehicleState> known = {Veh("c", kForward, 150, 20), Veh("b", kForward, 200, 18),
                                           Veh("a", kForward, 260, 6)};
  const formulation::Instance in = Build(known, true);
  const formulation::Vehicle &a = Row(in, "a"), &b = Row(in, "b"), &c = Row(in, "c");
  for (int j = 1; j <= in.horizon; ++j) {
    EXPECT_LE(b.s[j], a.s[j] - a.length - kGap + 1e-9) << "step " << j;
    EXPECT_LE(c.s[j], b.s[j] - b.length - kGap + 1e-9) << "step " << j;
  }
  EXPECT_DOUBLE_EQ(c.v.back(), a.v.back());  // the last one ends at the front one's speed
}

// Oncoming vehicles travel towards the ego (-s on its axis); the follower is the one farther
// away, and its body [ŝ - L, ŝ] must stay beyond its leader's far end by the gap.
TEST(QueuePrediction, AnOncomingFollowerStaysBehindItsLeader) {
  const std::vector<VehicleState> known = {Veh("near", kBackward, 600, 7), Veh("far", kBackward, 700, 18)};
  const formulation::Instance off = Build(known, false);
  EXPECT_LT(Row(off, "far").s.back() - Row(off, "far").length, Row(off, "near").s.back());
  const formulation::Instance on = Build(known, true);
  const formulation::Vehicle &near = Row(on, "near"), &far = Row(on, "far");
  EXPECT_EQ(near.s, Row(off, "near").s);
  for (int j = 1; j <= on.horizon; ++j)
    EXPECT_GE(far.s[j] - far.length, near.s[j] + kGap - 1e-9) << "step " << j;
  EXPECT_DOUBLE_EQ(far.v.back(), near.v.back());
}

// Vehicles in different lanes or directions are not a queue: an oncoming vehicle is not held
// behind an own-lane one, nor a same-direction vehicle behind an oncoming one.
TEST(QueuePrediction, OtherLanesAndDirectionsAreLeftAlone) {
  const std::vector<VehicleState> known = {Veh("own", kForward, 300, 5), Veh("onc", kBackward, 250, 15),
                                           Veh("fast", kForward, 200, 20, /*opposite=*/true)};
  const formulation::Instance off = Build(known, false);
  const formulation::Instance on = Build(known, true);
  for (const char* id : {"own", "onc", "fast"}) EXPECT_EQ(Row(on, id).s, Row(off, id).s) << id;
}

// Rows keep their order and count (SelectedRows: the selected vehicles first).
TEST(QueuePrediction, RowsKeepTheirOrder) {
  const std::vector<VehicleState> known = {Veh("fast", kForward, 200, 19.6), Veh("slow", kForward, 300, 8.7)};
  std::vector<Selected> selected;
  const formulation::Instance on = Build(known, true, &selected);
  ASSERT_GE(on.vehicles.size(), selected.size());
  for (size_t p = 0; p < selected.size(); ++p) EXPECT_EQ(on.vehicles[p].id, selected[p].track.state.id);
}

}  // namespace
}  // namespace overtake::control
