// Surrogate safety measures (sim/safety_measures.h), attempt outcomes (sim/attempt_outcomes.h)
// and the readers of SUMO's SSM output and emergency-braking warnings (sim/sumo_ssm.h), on
// hand-made scenes and on a real SUMO 1.15 SSM output (tests/sim/data/sumo115_ssm.xml).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "sim/attempt_outcomes.h"
#include "sim/events.h"
#include "sim/safety_measures.h"
#include "sim/sumo_ssm.h"
#include "tests/control/scene_builders.h"

namespace overtake::sim {
namespace {

using control::kBackward;
using control::kForward;
using control::Scene;
using control::testing::Veh;
constexpr double kDt = 0.1;
constexpr double kInf = std::numeric_limits<double>::infinity();

control::VehicleState Cav(const std::string& id, int dir, double x, double v, bool opposite = false) {
  return Veh(id, dir, x, v, opposite, true);
}

const PairTtc* Find(const std::vector<PairTtc>& pairs, const std::string& a, const std::string& b) {
  for (const PairTtc& p : pairs)
    if ((p.a == a && p.b == b) || (p.a == b && p.b == a)) return &p;
  return nullptr;
}

// Feeds `scenes` at t = 0.1, 0.2, ... (each with its predecessor as `previous`).
void Feed(SafetyMonitor& m, const std::vector<Scene>& scenes, double t0 = kDt, bool measured = true) {
  Scene previous = scenes.front();
  for (size_t k = 0; k < scenes.size(); ++k) {
    m.Update(t0 + k * kDt, previous, scenes[k], measured);
    previous = scenes[k];
  }
}

TEST(SafetyTtc, OwnLaneAndHeadOnValues) {
  const Scene scene = {
      Cav("c", kForward, 100, 20), Veh("h", kForward, 130, 10),   // gap 130 - 5 - 100 = 25, closing 10
      Veh("h2", kForward, 200, 8),                                   // HDV-HDV pair h-h2: not CAV-involved
      Cav("o", kForward, 500, 10, /*opposite=*/true),                // AB CAV in the BA lane
      Veh("b", kBackward, 560, 10),                                  // facing it: gap 560 - 500 = 60
      Cav("cb", kBackward, 1500, 15), Veh("hb", kBackward, 1480, 5),  // BA lane: gap 1500 - 1485 = 15
      Cav("slow", kForward, 1000, 5), Veh("fast", kForward, 1020, 9),  // not closing
  };
  const std::vector<PairTtc> pairs = AdjacentPairTtc(scene);
  const PairTtc* ch = Find(pairs, "c", "h");
  ASSERT_NE(ch, nullptr);
  EXPECT_EQ(ch->a, "c");  // the follower
  EXPECT_EQ(ch->kind, ConflictKind::kOwnLane);
  EXPECT_DOUBLE_EQ(ch->gap, 25.0);
  EXPECT_DOUBLE_EQ(ch->ttc, 2.5);
  const PairTtc* ob = Find(pairs, "o", "b");
  ASSERT_NE(ob, nullptr);
  EXPECT_EQ(ob->kind, ConflictKind::kHeadOn);
  EXPECT_DOUBLE_EQ(ob->gap, 60.0);
  EXPECT_DOUBLE_EQ(ob->ttc, 3.0);  // 60 / (10 + 10)
  const PairTtc* bb = Find(pairs, "cb", "hb");
  ASSERT_NE(bb, nullptr);
  EXPECT_DOUBLE_EQ(bb->gap, 15.0);
  EXPECT_DOUBLE_EQ(bb->ttc, 1.5);
  const PairTtc* sf = Find(pairs, "slow", "fast");
  ASSERT_NE(sf, nullptr);
  EXPECT_EQ(sf->ttc, kInf);
  EXPECT_EQ(Find(pairs, "h", "h2"), nullptr);  // HDV-HDV
  EXPECT_EQ(Find(pairs, "c", "h2"), nullptr);  // not adjacent: h is between
  // Head-on pairs: o-b (each the other's nearest oncoming vehicle: reported once), and o with
  // hb and cb, whose nearest oncoming vehicle o is, behind their same-direction leaders.
  int head_on = 0;
  for (const PairTtc& p : pairs) head_on += p.kind == ConflictKind::kHeadOn;
  EXPECT_EQ(head_on, 3);
  ASSERT_NE(Find(pairs, "o", "hb"), nullptr);
  EXPECT_DOUBLE_EQ(Find(pairs, "o", "hb")->ttc, 980.0 / 15.0);
  EXPECT_NE(Find(pairs, "o", "cb"), nullptr);
}

TEST(SafetyTtc, OverlapIsZeroAndOncomingBehindALeaderStillCounts) {
  // c's front is 2 m into h's body: a collision, TTC 0 even though c is slower.
  const std::vector<PairTtc> overlap = AdjacentPairTtc({Cav("c", kForward, 102, 5), Veh("h", kForward, 105, 10)});
  ASSERT_EQ(overlap.size(), 1u);
  EXPECT_DOUBLE_EQ(overlap[0].ttc, 0.0);
  // Two AB CAVs in the BA lane and one BA HDV: the rear CAV's nearest oncoming vehicle is the
  // HDV even with the other CAV between them.
  const std::vector<PairTtc> pairs = AdjacentPairTtc(
      {Cav("r", kForward, 400, 15, true), Cav("f", kForward, 430, 15, true), Veh("b", kBackward, 500, 10)});
  ASSERT_NE(Find(pairs, "r", "b"), nullptr);
  EXPECT_DOUBLE_EQ(Find(pairs, "r", "b")->ttc, 100.0 / 25.0);
  EXPECT_DOUBLE_EQ(Find(pairs, "f", "b")->ttc, 70.0 / 25.0);
  EXPECT_DOUBLE_EQ(Find(pairs, "r", "f")->gap, 25.0);
}

// c 10 m behind h: TTC 1 s when c drives 20 and h 10, undefined when both drive 10.
Scene Pair(bool conflict) { return {Cav("c", kForward, 100, conflict ? 20 : 10), Veh("h", kForward, 115, 10)}; }

TEST(SafetyConflicts, OncePerEpisodeAndAgainAfterOneSecond) {
  SafetyMonitor m;
  std::vector<Scene> scenes;
  auto add = [&](bool conflict, int steps) {
    for (int i = 0; i < steps; ++i) scenes.push_back(Pair(conflict));
  };
  add(true, 5);   // t 0.1-0.5
  add(false, 9);  // 0.9 s above: the same episode
  add(true, 1);   // t 1.5
  add(false, 10); // 1.0 s above: the episode ends
  add(true, 2);   // t 2.6-2.7: a new one
  Feed(m, scenes);
  ASSERT_EQ(m.conflicts().size(), 2u);
  EXPECT_NEAR(m.conflicts()[0].start, 0.1, 1e-9);
  EXPECT_NEAR(m.conflicts()[0].last, 1.5, 1e-9);
  EXPECT_NEAR(m.conflicts()[1].start, 2.6, 1e-9);
  EXPECT_EQ(m.conflicts()[0].kind, ConflictKind::kOwnLane);
  EXPECT_DOUBLE_EQ(m.conflicts()[0].min_ttc, 1.0);
  const nlohmann::json j = m.Json();
  EXPECT_EQ(j["conflicts"], 2);
  EXPECT_EQ(j["conflicts_own_lane"], 2);
  EXPECT_EQ(j["conflicts_head_on"], 0);
  EXPECT_DOUBLE_EQ(j["min_ttc_s"].get<double>(), 1.0);
}

TEST(SafetyConflicts, ThresholdIsASettingAndLeavingEndsTheEpisode) {
  SafetySettings s;
  s.ttc_threshold = 0.9;  // TTC 1 s is no conflict
  SafetyMonitor strict(s);
  Feed(strict, {Pair(true), Pair(true)});
  EXPECT_EQ(strict.Json()["conflicts"], 0);

  SafetyMonitor boundary;  // TTC exactly 1.5 s (gap 15 m, closing 10 m/s) is a conflict
  Feed(boundary, {{Cav("c", kForward, 100, 20), Veh("h", kForward, 120, 10)}});
  EXPECT_EQ(boundary.Json()["conflicts"], 1);

  SafetyMonitor m;
  Scene gone = {Veh("h", kForward, 115, 10)};  // c left the road
  Feed(m, {Pair(true), gone, Pair(true)});
  EXPECT_EQ(m.conflicts().size(), 2u);
}

TEST(SafetyConflicts, HeadOnKindAndUnmeasuredWarmup) {
  SafetyMonitor m;
  const Scene s = {Cav("o", kForward, 500, 10, true), Veh("b", kBackward, 520, 10)};  // TTC 1 s
  m.Update(0.1, s, s, /*measured=*/false);
  EXPECT_EQ(m.Json()["conflicts"], 0);  // started in the warm-up
  EXPECT_TRUE(m.Json()["min_ttc_s"].is_null());
  EXPECT_EQ(m.conflicts().size(), 1u);
  EXPECT_EQ(m.conflicts()[0].kind, ConflictKind::kHeadOn);
  m.Update(5.0, s, s, true);  // long after: a new, measured episode
  EXPECT_EQ(m.Json()["conflicts_head_on"], 1);
  EXPECT_DOUBLE_EQ(m.Json()["min_ttc_s"].get<double>(), 1.0);
}

// HDV h at x = 100 driving 14 m/s; CAV c ahead of it at x = 116 (bumper gap 11 m).
Scene CutIn(double h_speed, bool c_opposite) {
  return {Veh("h", kForward, 100, h_speed), Cav("c", kForward, 116, 10, c_opposite)};
}

TEST(SafetyHardBrakes, CavCutInThenHardBrakeIsCavCaused) {
  SafetyMonitor m;
  // c overtakes in the oncoming lane, returns in front of the faster h at t = 0.2; h brakes at
  // 6 m/s² at t = 0.4 and 0.5 (one episode).
  Feed(m, {CutIn(14, true), CutIn(14, false), CutIn(14, false), CutIn(13.4, false), CutIn(12.8, false),
           CutIn(12.8, false)});
  ASSERT_EQ(m.hard_brakes().size(), 1u);
  const HardBrake& b = m.hard_brakes()[0];
  EXPECT_EQ(b.hdv, "h");
  EXPECT_EQ(b.cav, "c");
  EXPECT_NEAR(b.cav_lane_change_time, 0.2, 1e-9);
  EXPECT_NEAR(b.max_decel, 6.0, 1e-9);
  EXPECT_EQ(m.Json()["hdv_hard_brakes"], 1);
  EXPECT_EQ(m.Json()["hdv_hard_brakes_cav_caused"], 1);
}

TEST(SafetyHardBrakes, ComfortableBrakingIsNotHard) {
  SafetyMonitor m;
  // 3 m/s², then exactly the comfortable 4.5 m/s² (a drop of 0.45 per step).
  Feed(m, {CutIn(14, true), CutIn(14, false), CutIn(13.7, false), CutIn(13.4, false), CutIn(12.95, false),
           CutIn(12.5, false)});
  EXPECT_EQ(m.hard_brakes().size(), 0u);
  EXPECT_EQ(m.Json()["hdv_hard_brakes"], 0);
}

TEST(SafetyHardBrakes, HardBrakeWithoutANearbyCavLaneChangeIsNotCavCaused) {
  SafetyMonitor m;
  // c has been in the own lane all along.
  Feed(m, {CutIn(14, false), CutIn(14, false), CutIn(13.4, false)});
  ASSERT_EQ(m.hard_brakes().size(), 1u);
  EXPECT_FALSE(m.hard_brakes()[0].cav_caused());
  EXPECT_EQ(m.Json()["hdv_hard_brakes"], 1);
  EXPECT_EQ(m.Json()["hdv_hard_brakes_cav_caused"], 0);
  EXPECT_EQ(m.Json()["hdv_hard_brakes_cav_facing"], 0);  // c drives ahead of h, not facing it

  // c returned 2.5 s before the brake: outside the 2 s window.
  SafetyMonitor late;
  std::vector<Scene> scenes = {CutIn(14, true)};
  for (int i = 0; i < 25; ++i) scenes.push_back(CutIn(14, false));  // return at t = 0.2
  scenes.push_back(CutIn(13.4, false));                              // brake at t = 2.7
  Feed(late, scenes);
  ASSERT_EQ(late.hard_brakes().size(), 1u);
  EXPECT_FALSE(late.hard_brakes()[0].cav_caused());

  // A CAV changing lanes far ahead (beyond 50 m and not the nearest leader) is not the cause.
  SafetyMonitor far;
  auto scene = [](double h_speed, bool opposite) {
    return Scene{Veh("h", kForward, 100, h_speed), Veh("h1", kForward, 120, 14), Cav("c", kForward, 300, 10, opposite)};
  };
  Feed(far, {scene(14, true), scene(14, false), scene(13.4, false)});
  ASSERT_EQ(far.hard_brakes().size(), 1u);
  EXPECT_FALSE(far.hard_brakes()[0].cav_caused());
}

TEST(SafetyHardBrakes, BrakingForACavStandingInTheHdvsLaneIsCavFacing) {
  SafetyMonitor m;
  // CAV c has stood in the BA lane (x = 800) for 3 s; BA HDV b, 30 m away, brakes at 8 m/s².
  auto scene = [](double b_speed, bool c_out) {
    return Scene{Cav("c", kForward, 800, 0, c_out), Veh("b", kBackward, 830, b_speed)};
  };
  std::vector<Scene> scenes = {scene(10, false)};
  for (int i = 0; i < 30; ++i) scenes.push_back(scene(10, true));  // out at t = 0.2
  scenes.push_back(scene(9.2, true));                                // t = 3.2
  Feed(m, scenes);
  ASSERT_EQ(m.hard_brakes().size(), 1u);
  EXPECT_FALSE(m.hard_brakes()[0].cav_caused());
  EXPECT_TRUE(m.hard_brakes()[0].cav_facing());
  EXPECT_EQ(m.hard_brakes()[0].facing_cav, "c");
  EXPECT_EQ(m.Json()["hdv_hard_brakes_cav_caused"], 0);
  EXPECT_EQ(m.Json()["hdv_hard_brakes_cav_facing"], 1);
  // Within 2 s of its change into the lane the same brake is CAV-caused, not "facing".
  SafetyMonitor soon;
  Feed(soon, {scene(10, false), scene(10, true), scene(9.2, true)});
  ASSERT_EQ(soon.hard_brakes().size(), 1u);
  EXPECT_EQ(soon.hard_brakes()[0].cav, "c");
  EXPECT_FALSE(soon.hard_brakes()[0].cav_facing());
}

// CAV c in the oncoming lane at `speed` (or back in its own lane).
Scene Stand(double speed, bool opposite = true) {
  return {Cav("c", kForward, 800, speed, opposite), Veh("b", kBackward, 820, 0)};
}

TEST(SafetyStandoffs, OncePerEpisodeWithItsDuration) {
  SafetyMonitor m;
  std::vector<Scene> scenes;
  for (int i = 0; i < 10; ++i) scenes.push_back(Stand(0.5));          // 1.0 s standing
  for (int i = 0; i < 3; ++i) scenes.push_back(Stand(2.0));           // 0.3 s moving: same episode
  for (int i = 0; i < 5; ++i) scenes.push_back(Stand(0.0));           // 0.5 s standing
  for (int i = 0; i < 20; ++i) scenes.push_back(Stand(0.0, false));   // back in its lane for 2 s
  for (int i = 0; i < 4; ++i) scenes.push_back(Stand(0.2));           // a second standoff
  Feed(m, scenes);
  m.Finish(10.0);
  ASSERT_EQ(m.standoffs().size(), 2u);
  EXPECT_NEAR(m.standoffs()[0].duration, 1.5, 1e-9);
  EXPECT_NEAR(m.standoffs()[1].duration, 0.4, 1e-9);
  const nlohmann::json j = m.Json();
  EXPECT_EQ(j["standoffs"], 2);
  EXPECT_NEAR(j["standoff_s"].get<double>(), 1.9, 1e-9);
  EXPECT_NEAR(j["standoff_max_s"].get<double>(), 1.5, 1e-9);
}

TEST(SafetyStandoffs, OnlyCavsInTheOncomingLane) {
  SafetyMonitor m;
  Feed(m, {Stand(0.0, false), {Veh("h", kForward, 800, 0, /*opposite=*/true), Veh("b", kBackward, 820, 0)}});
  EXPECT_EQ(m.standoffs().size(), 0u);
}

TEST(SafetyAttempts, MinTtcAndConflictsInsideTheAttempt) {
  SafetyMonitor m;
  std::vector<Scene> scenes;
  for (int i = 0; i < 5; ++i) scenes.push_back(Pair(false));  // t 0.1-0.5: TTC undefined
  for (int i = 0; i < 3; ++i) scenes.push_back(Pair(true));   // t 0.6-0.8: TTC 1 s, a conflict
  for (int i = 0; i < 15; ++i) scenes.push_back({Cav("c", kForward, 100, 12), Veh("h", kForward, 125, 10)});  // TTC 10
  Feed(m, scenes);
  const AttemptSafety early = m.ForAttempt("c", 0.1, 0.5);
  EXPECT_EQ(early.min_ttc, kInf);
  EXPECT_EQ(early.conflicts, 0);
  const AttemptSafety during = m.ForAttempt("c", 0.7, 1.5);
  EXPECT_DOUBLE_EQ(during.min_ttc, 1.0);
  EXPECT_EQ(during.conflicts, 1);
  const AttemptSafety later = m.ForAttempt("c", 1.0, 2.0);
  EXPECT_DOUBLE_EQ(later.min_ttc, 10.0);
  EXPECT_EQ(later.conflicts, 0);
  EXPECT_EQ(m.ForAttempt("nobody", 0, 10).min_ttc, kInf);
}

TEST(SafetyJson, NullMinTtcWhenNeverFiniteAndEventsList) {
  SafetyMonitor m;
  Feed(m, {Pair(false), Pair(false)});
  const nlohmann::json j = m.Json();
  EXPECT_TRUE(j["min_ttc_s"].is_null());
  for (const char* k : {"conflicts", "conflicts_own_lane", "conflicts_head_on", "hdv_hard_brakes",
                        "hdv_hard_brakes_cav_caused", "standoffs", "standoff_s", "ttc_threshold_s"})
    EXPECT_TRUE(j.contains(k)) << k;
  Feed(m, {Pair(true)}, 5.0);
  ASSERT_EQ(m.EventsJson().size(), 1u);
  EXPECT_EQ(m.EventsJson()[0]["event"], "conflict");
  EXPECT_EQ(m.EventsJson()[0]["type"], "own_lane");
}

Attempt MakeAttempt(double start, double end, const std::string& outcome, int passed, const std::string& ended_by) {
  Attempt a;
  a.cav = "cav";
  a.start = start;
  a.end = end;
  a.outcome = outcome;
  a.passed = passed;
  a.success = outcome == "success";
  a.ended_by = ended_by;
  return a;
}

TEST(AttemptOutcomes, ShortAbortsAndHowAttemptsEnded) {
  const std::vector<Attempt> attempts = {
      MakeAttempt(10.0, 11.5, "failed", 0, "fallback"),  // short abort
      MakeAttempt(20.0, 22.0, "failed", 0, "plan"),      // short abort: exactly 2 s
      MakeAttempt(30.0, 32.1, "failed", 0, "plan"),      // not short
      MakeAttempt(40.0, 41.0, "success", 1, "fallback"), // passed (a fallback cut-in)
      MakeAttempt(50.0, 51.0, "failed", 0, "sumo"),      // short abort, SUMO returned it
      MakeAttempt(60.0, 61.0, "left", 0, ""),
      MakeAttempt(70.0, 70.5, "unfinished", 0, ""),
      MakeAttempt(1.0, 2.0, "failed", 0, "plan"),        // in the warm-up: not counted
  };
  const AttemptOutcomes o = SummarizeAttempts(attempts, 5.0);
  EXPECT_EQ(o.attempts, 7);
  EXPECT_EQ(o.short_aborts, 3);
  EXPECT_EQ(o.passed, 1);
  EXPECT_EQ(o.passed_by_fallback, 1);
  EXPECT_EQ(o.aborted_by_plan, 2);
  EXPECT_EQ(o.returned_by_fallback, 1);
  EXPECT_EQ(o.returned_by_sumo, 1);
  EXPECT_EQ(o.left_road, 1);
  EXPECT_EQ(o.unfinished, 1);
  const nlohmann::json j = AttemptOutcomesJson(o);
  EXPECT_EQ(j["short_aborts"], 3);
  EXPECT_NEAR(j["short_abort_ratio"].get<double>(), 3.0 / 7.0, 1e-12);
  EXPECT_EQ(j["attempts_by_end"]["returned_by_fallback"], 1);
}

TEST(AttemptOutcomes, EventDetectorRecordsWhoCommandedTheReturn) {
  EventDetector ev(2000);
  auto road = [](double x, bool out) {
    return Scene{Cav("cav", kForward, x, 15, out), Veh("hdv", kForward, 130, 8)};
  };
  ev.NoteReturnCommand("cav", false);  // no open attempt: ignored
  ev.Update(0.1, road(100, true));
  ev.NoteReturnCommand("cav", false);
  ev.NoteReturnCommand("cav", true);  // the latest command wins
  ev.Update(0.2, road(101, false));
  ev.Update(0.3, road(102, true));
  ev.Update(0.4, road(103, false));  // returned with no command: SUMO
  ev.Update(0.5, road(104, true));
  ev.NoteReturnCommand("cav", true);
  ev.Update(0.6, {Veh("hdv", kForward, 130, 8)});  // left the road
  ASSERT_EQ(ev.attempts().size(), 3u);
  EXPECT_EQ(ev.attempts()[0].ended_by, "fallback");
  EXPECT_EQ(ev.attempts()[1].ended_by, "sumo");
  EXPECT_EQ(ev.attempts()[2].outcome, "left");
  EXPECT_EQ(ev.attempts()[2].ended_by, "");
  const AttemptOutcomes o = SummarizeAttempts(ev.attempts(), 0.0);
  EXPECT_EQ(o.returned_by_fallback, 1);
  EXPECT_EQ(o.returned_by_sumo, 1);
  EXPECT_EQ(o.left_road, 1);
  EXPECT_EQ(o.short_aborts, 2);
}

TEST(SumoSsm, ArgumentsEnableTheDeviceWithoutProbability) {
  const std::vector<std::string> both = SumoCrossCheckArguments("/run");
  ASSERT_GE(both.size(), 2u);
  EXPECT_NE(std::find(both.begin(), both.end(), "/run/sumo-ssm.xml"), both.end());
  EXPECT_EQ(both[both.size() - 2], "--emergencydecel.warning-threshold");
  EXPECT_EQ(both.back(), "0.0001");

  const std::vector<std::string> args = SsmSumoArguments("/run/sumo-ssm.xml");
  auto value = [&](const std::string& key) -> std::string {
    for (size_t i = 0; i + 1 < args.size(); ++i)
      if (args[i] == key) return args[i + 1];
    return "<absent>";
  };
  EXPECT_EQ(value("--device.ssm.measures"), "TTC DRAC PET");
  EXPECT_EQ(value("--device.ssm.thresholds"), "1.5 3 2");
  EXPECT_EQ(value("--device.ssm.file"), "/run/sumo-ssm.xml");
  EXPECT_EQ(value("--device.ssm.range"), "100");
  EXPECT_EQ(value("--device.ssm.probability"), "<absent>");  // it would equip every vehicle
}

TEST(SumoSsm, ParsesTheRealSumo115Output) {
  const auto encounters = ReadSsmFile("tests/sim/data/sumo115_ssm.xml");
  ASSERT_TRUE(encounters.has_value());
  ASSERT_EQ(encounters->size(), 7u);
  const SsmEncounter& first = (*encounters)[0];
  EXPECT_EQ(first.ego, "c1");
  EXPECT_EQ(first.foe, "h1");
  EXPECT_DOUBLE_EQ(first.begin, 3.3);
  EXPECT_DOUBLE_EQ(first.end, 39.9);
  EXPECT_DOUBLE_EQ(*first.min_ttc, 1.67);
  EXPECT_DOUBLE_EQ(first.min_ttc_time, 5.2);
  EXPECT_EQ(first.min_ttc_type, 2);
  EXPECT_EQ((*encounters)[1].min_ttc_type, 20);

  const SsmSummary all = SummarizeSsm(*encounters, 1.5, 0.0);
  EXPECT_EQ(all.records, 7);
  EXPECT_EQ(all.conflicts, 5);  // c1-h1 is above 1.5 s; cav.a-cav.b is one encounter in two records
  EXPECT_EQ(all.conflicts_own_lane, 2);
  EXPECT_EQ(all.conflicts_head_on, 3);
  EXPECT_DOUBLE_EQ(*all.min_ttc, 0.67);
  const SsmSummary measured = SummarizeSsm(*encounters, 1.5, 100.0);
  EXPECT_EQ(measured.conflicts, 2);
  EXPECT_DOUBLE_EQ(*measured.min_ttc, 1.2);
  const nlohmann::json j = SsmJson(measured);
  EXPECT_EQ(j["sumo_ssm_conflicts"], 2);
  EXPECT_EQ(j["sumo_ssm_conflicts_head_on"], 2);
  EXPECT_DOUBLE_EQ(j["sumo_ssm_min_ttc_s"].get<double>(), 1.2);

  EXPECT_FALSE(ReadSsmFile("tests/sim/data/no-such-file.xml").has_value());
}

TEST(SumoSsm, ParsesTheOutputOfTheClosedLoop) {
  // `overtake simulate --config experiments/configs/demo.toml --set sim.sumo_ssm=true` (180 s,
  // flow 6, cooperative MPC, seed 7): the whole file. Our SafetyMonitor on the same run found the
  // same 13 conflicts (12 own lane, 1 head-on), min TTC 1.177 s (docs/decisions/sim.md).
  const auto encounters = ReadSsmFile("tests/sim/data/sumo115_ssm_demo.xml");
  ASSERT_TRUE(encounters.has_value());
  EXPECT_EQ(encounters->size(), 16u);
  const SsmSummary s = SummarizeSsm(*encounters, 1.5, 30.0);
  EXPECT_EQ(s.records, 16);
  EXPECT_EQ(s.conflicts, 13);  // 1.51, 1.52 and 1.60 s are above the threshold
  EXPECT_EQ(s.conflicts_own_lane, 12);
  EXPECT_EQ(s.conflicts_head_on, 1);
  EXPECT_DOUBLE_EQ(*s.min_ttc, 1.18);
}

TEST(SumoSsm, NotAvailableTtcAndNoRecords) {
  const std::string text =
      "<SSMLog>\n  <conflict begin=\"1.00\" end=\"2.00\" ego=\"a\" foe=\"b\">\n"
      "    <minTTC time=\"NA\" position=\"NA\" type=\"NA\" value=\"NA\"/>\n"
      "    <maxDRAC time=\"1.50\" position=\"1,2\" type=\"2\" value=\"3.50\"/>\n  </conflict>\n</SSMLog>\n";
  const std::vector<SsmEncounter> e = ParseSsmXml(text);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_FALSE(e[0].min_ttc.has_value());
  const SsmSummary s = SummarizeSsm(e, 1.5, 0.0);
  EXPECT_EQ(s.conflicts, 0);
  EXPECT_TRUE(SsmJson(s)["sumo_ssm_min_ttc_s"].is_null());
  EXPECT_THROW(ParseSsmXml("<conflict begin=\"x\" end=\"1\" ego=\"a\" foe=\"b\"></conflict>"), std::runtime_error);
}

TEST(SumoSsm, EmergencyBrakingWarnings) {
  // Hand-made lines in SUMO 1.15's format (real ones: SafetyOnSumo below).
  const std::string log =
      "Warning: Vehicle 'hdv.ab.3' performs emergency braking on lane 'AB_0' with decel=9.00, wished=4.50, "
      "severity=1.00, time=301.10.\n"
      "Warning: Vehicle 'hdv.ab.3' performs emergency braking on lane 'AB_0' with decel=7.10, wished=4.50, "
      "severity=0.58, time=301.20.\n"
      "Warning: Teleporting vehicle 'hdv.ba.1'; waited too long (jam), lane='BA_0', time=320.00.\n"
      "Warning: Vehicle 'hdv.ab.3' performs emergency braking on lane 'AB_0' with decel=6.00, wished=4.50, "
      "severity=0.33, time=305.00.\n"
      "Warning: Vehicle 'cav.ab.1' performs emergency braking on lane 'AB_0' with decel=40.00, wished=9.00, "
      "severity=31001.00, time=1.10.\n";
  const std::vector<SumoEmergencyBrake> w = ParseEmergencyBraking(log);
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[0].vehicle, "hdv.ab.3");
  EXPECT_DOUBLE_EQ(w[0].time, 301.1);
  EXPECT_DOUBLE_EQ(w[0].decel, 9.0);
  EXPECT_DOUBLE_EQ(w[0].wished, 4.5);
  const auto hdv = [](const std::string& id) { return id.rfind("hdv.", 0) == 0; };
  EXPECT_EQ(CountEmergencyBrakeEpisodes(w, hdv, 300.0), 2);  // 301.1-301.2 once, 305.0 again
  EXPECT_EQ(CountEmergencyBrakeEpisodes(w, hdv, 302.0), 1);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Scenes recorded from SUMO 1.15 (libsumo, the project's road and vTypes, read as SumoWorld
// reads them): CAV c overtakes the 14 m/s HDV h, returns 2 m in front of it at t = 8.6 and brakes
// at 20 m/s² to 4 m/s. The same run wrote the last <conflict> of sumo115_ssm.xml and
// sumo115_emergency_braking.log (--emergencydecel.warning-threshold 1e-4).
std::vector<std::pair<double, Scene>> RecordedScenes(const std::string& path) {
  std::vector<std::pair<double, Scene>> out;
  std::istringstream in(ReadText(path));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    if (f.size() != 7) continue;
    const double t = std::stod(f[0]);
    if (out.empty() || std::fabs(out.back().first - t) > 1e-6) out.push_back({t, {}});
    out.back().second.push_back(Veh(f[1], std::stoi(f[3]), std::stod(f[4]), std::stod(f[5]), f[6] == "1", f[2] == "1"));
  }
  return out;
}

TEST(SafetyOnSumo, CutInAgreesWithSsmAndEmergencyWarnings) {
  const auto scenes = RecordedScenes("tests/sim/data/sumo115_cut_in_scenes.csv");
  ASSERT_GT(scenes.size(), 40u);
  SafetyMonitor m;
  Scene previous = scenes.front().second;
  for (const auto& [t, scene] : scenes) {
    m.Update(t, previous, scene, true);
    previous = scene;
  }
  m.Finish(scenes.back().first);
  // SUMO's SSM device on c: one encounter with h, min TTC 0.67 s (two decimals), labelled with
  // the start of the step (0.1 s before the scene that shows it).
  const auto ssm = ReadSsmFile("tests/sim/data/sumo115_ssm.xml");
  ASSERT_TRUE(ssm.has_value());
  const SsmEncounter& sumo = ssm->back();
  ASSERT_EQ(sumo.ego, "c");
  ASSERT_EQ(m.conflicts().size(), 1u);
  const ConflictEpisode& e = m.conflicts()[0];
  EXPECT_EQ(e.kind, ConflictKind::kOwnLane);
  EXPECT_TRUE(e.Involves("c") && e.Involves("h"));
  EXPECT_NEAR(e.min_ttc, *sumo.min_ttc, 0.005);
  EXPECT_NEAR(e.min_ttc_time, sumo.min_ttc_time + 0.1, 1e-6);
  // The hard brake of h, caused by c's return; SUMO warned for h in one episode, from the step
  // before the one where the scenes show the first hard deceleration.
  ASSERT_EQ(m.hard_brakes().size(), 1u);
  const HardBrake& b = m.hard_brakes()[0];
  EXPECT_EQ(b.hdv, "h");
  EXPECT_EQ(b.cav, "c");
  EXPECT_NEAR(b.cav_lane_change_time, 8.6, 1e-6);
  EXPECT_NEAR(b.max_decel, 9.0, 0.01);
  const std::vector<SumoEmergencyBrake> w = ParseEmergencyBraking(ReadText("tests/sim/data/sumo115_emergency_braking.log"));
  ASSERT_EQ(w.size(), 6u);
  const auto is_h = [](const std::string& id) { return id == "h"; };
  EXPECT_EQ(CountEmergencyBrakeEpisodes(w, is_h, 0.0), 1);
  EXPECT_NEAR(w[1].time + 0.1, b.start, 1e-6);
  EXPECT_DOUBLE_EQ(w[1].decel, 5.74);
}

}  // namespace
}  // namespace overtake::sim
