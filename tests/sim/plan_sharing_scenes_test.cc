// SUMO scenes for plan sharing (v2v.share_plans): each is run with and without shared plans,
// so that every assertion on the plan run has its measured contrast.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "tests/sim/scene_runs.h"

namespace {

using namespace overtake::test_support;  // scene runs (scene_runs.h)

// The first controller period at which each CAV commands a speed more than 0.1 m/s below its
// own (solves.csv), by CAV id.
std::map<std::string, double> FirstBraking(const std::string& name) {
  std::map<std::string, double> out;
  for (const auto& r : ReadCsv(TempRoot() / name / "solves.csv"))
    if (std::stod(r.at("target_speed")) < std::stod(r.at("speed")) - 0.1) out.emplace(r.at("vehicle"), std::stod(r.at("time_s")));
  return out;
}

std::string Plans(bool on) { return std::string("v2v.share_plans=") + (on ? "true" : "false"); }

// 1. A follower CAV behind a braking CAV leader. Two CAVs at 20 m/s, 40 m apart, towards a
// standing HDV the leader sees at 150 m (its sensor range); the follower selects only its
// nearest leader (control.selection.own_leaders = 1), so it brakes on what it predicts of the
// leader alone (with the paper's 3 own-lane leaders it would also brake for the standing HDV
// it knows over V2V, at the same time as the leader).
// Measured (cooperative): the leader brakes first at 8.0 s; on regression the follower sees
// its speed drop one period later and brakes at 8.5 s; on the leader's plan at 8.0 s. The
// regression projects the slope over 4 steps (cav.accel_horizon = 4, the safe profile's default
// before issue 21): with 1 the follower, seeing only the leader, pulls out beside it at 18 s and
// SUMO 1.15 aborts in its own opposite-lane arithmetic (MSLaneChanger::computeOvertakingTime,
// `t >= 0`), so the scene keeps the prediction it was measured with.
TEST(PlanSharingScenes, FollowerBrakesOnTheLeadersPlanOnePeriodEarlier) {
  const std::vector<std::string> entries = {Hdv("ab", 700, 0), Cav(400, 20), Cav(360, 20)};
  std::map<std::string, double> first[2];
  for (bool on : {false, true}) {
    const std::string name = std::string("braking_leader_") + (on ? "plans" : "regression");
    const nlohmann::json m =
        Simulate(name, SceneSets(entries, 30, {"control.selection.own_leaders=1", "cav.accel_horizon=4", Plans(on)}));
    ASSERT_FALSE(m.empty());
    ExpectAllPlacedAtStart(ReadTrajectories(name), entries.size());
    EXPECT_EQ(m["cav_collisions"], 0) << m["collisions"].dump();
    EXPECT_EQ(m["fallbacks"], 0);
    EXPECT_EQ(m["cav_predictions"]["plan"].get<int>() > 0, on);
    first[on] = FirstBraking(name);
    ASSERT_EQ(first[on].size(), 2u) << name << ": both CAVs brake";
  }
  const std::string leader = "cav.ab.s1", follower = "cav.ab.s2";
  EXPECT_DOUBLE_EQ(first[0].at(leader), first[1].at(leader));  // the leader does not change
  EXPECT_DOUBLE_EQ(first[1].at(follower), first[1].at(leader));  // on the plan: the same period
  EXPECT_DOUBLE_EQ(first[0].at(follower), first[0].at(leader) + 0.5);  // on regression: one later
}

// Periods in which both CAVs of a scene drive in their oncoming lane (trajectories, 0.1 s).
int SamplesWithBothOut(const Trajectories& t) {
  int both = 0;
  for (const auto& scene : t.scenes) {
    int out = 0;
    for (const Sample& v : scene) out += v.type == "cav" && v.lane == 1;
    both += out >= 2;
  }
  return both;
}

// 2. Two CAVs facing each other, each behind a slow HDV (6 m/s), 60 m behind it, with the two
// HDVs `gap` m apart: both want the stretch between them at the same time (global mode, where
// a lone CAV passes; in cooperative mode the leader hides too much of the oncoming lane).
std::vector<std::string> HeadOnEntries(double gap) {
  const double hdv_ba_x = 560 + gap;  // the B->A HDV on the global axis; B->A position = 2000 - x
  return {Cav(500, 12), Hdv("ab", 560, 6), Cav(2000 - hdv_ba_x - 60, 12, "ba"), Hdv("ba", 2000 - hdv_ba_x, 6)};
}

nlohmann::json HeadOn(const std::string& name, double gap, bool plans) {
  return Simulate(name, SceneSets(HeadOnEntries(gap), 40, {"cav.mode=\"global\"", Plans(plans)}));
}

void ExpectCleanPasses(const nlohmann::json& m, const std::string& name) {
  EXPECT_EQ(m["attempts"], 2) << name;
  EXPECT_EQ(m["successes"], 2) << name;
  EXPECT_EQ(m["short_aborts"], 0) << name;
  EXPECT_EQ(m["standoffs"], 0) << name;
  EXPECT_EQ(m["conflicts"], 0) << name;
  EXPECT_EQ(m["cav_collisions"], 0) << name << m["collisions"].dump();
}

// a) HDVs 200 m apart: one pass at a time fits. With plans, the CAV whose plan claimed the
// stretch first keeps it (HasRightOfWay). Measured (solves.csv): from 2.5 s cav.ab.s0's chosen
// plan is a pass that pulls out at a later step (its claim), and cav.ba.s2, deciding first in
// each period, stays; cav.ab.s0 pulls out at 3.5 s and cav.ba.s2 passes once it is back
// (24.6 s): exactly one goes at a time, no double pull-out, no abort. (Without plans the B->A
// CAV goes first, at 3.5 s, and the other yields to its turn signal.)
TEST(PlanSharingScenes, TwoCavsContendingForOneStretchExactlyOneGoes) {
  const nlohmann::json m = HeadOn("head_on_200_plans", 200, true);
  ASSERT_FALSE(m.empty());
  const Trajectories t = ReadTrajectories("head_on_200_plans");
  ExpectAllPlacedAtStart(t, 4);
  ExpectCleanPasses(m, "head_on_200_plans");
  EXPECT_EQ(SamplesWithBothOut(t), 0);
  const auto events = Events("head_on_200_plans");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_LE(std::stod(events[0].at("end_s")), std::stod(events[1].at("start_s")));  // one after the other
}

// b) HDVs 270 m apart: the two passes fit side by side. With plans each CAV knows the other
// returns in time and both pass at 4.6 s, in their oncoming lanes at the same time with no
// conflict; without plans the B->A CAV goes first and the other, predicting it to stay in the
// oncoming lane, waits until 32.1 s. (At 250 m this held until the pass plan kept the shield's
// pull-out stopping distance, control.pull_out_cap: the pull-outs come a period later, at
// 4.6 s instead of 3.6 s, and then 250 m no longer fits both.)
TEST(PlanSharingScenes, CompatiblePlansPassSideBySide) {
  const nlohmann::json with = HeadOn("head_on_270_plans", 270, true);
  const nlohmann::json without = HeadOn("head_on_270_regression", 270, false);
  ASSERT_FALSE(with.empty());
  ASSERT_FALSE(without.empty());
  ExpectCleanPasses(with, "head_on_270_plans");
  ExpectCleanPasses(without, "head_on_270_regression");
  EXPECT_GT(SamplesWithBothOut(ReadTrajectories("head_on_270_plans")), 0);
  EXPECT_EQ(SamplesWithBothOut(ReadTrajectories("head_on_270_regression")), 0);
  double last_start[2] = {0, 0};
  for (int on : {0, 1})
    for (const auto& e : Events(on ? "head_on_270_plans" : "head_on_270_regression"))
      last_start[on] = std::max(last_start[on], std::stod(e.at("start_s")));
  EXPECT_LT(last_start[1] + 10.0, last_start[0]);  // the second pass starts more than 10 s sooner
}

// 3. The braking-leader scene of 1 on a grid that is not exact in binary: Ts = 0.3 s of 0.1 s
// steps, a 16-step horizon, plans and tracks 0.6 s (two periods) late. Every CAV decides at
// every multiple of 0.3 s, written as its decimal; the delay is two whole periods, so the
// follower, braking on the leader's plan, brakes exactly two periods later than without delay.
// Measured: the leader brakes at 9.9 s; the follower on regression at 11.1 s with or without
// delay (it senses the leader itself), on plans at 10.8 s without delay and 11.4 s with it.
// (tests/control/time_grid_test.cc checks each age, delay and timeout on such grids exactly.)
TEST(PlanSharingScenes, DelayedPlansOnAThreeTenthsGrid) {
  const std::vector<std::string> entries = {Hdv("ab", 700, 0), Cav(400, 20), Cav(360, 20)};
  struct Variant {
    std::string name;
    bool plans;
    std::string delay;
  };
  const std::vector<Variant> variants = {
      {"grid_0.3_regression_late", false, "0.6"}, {"grid_0.3_plans", true, "0"}, {"grid_0.3_plans_late", true, "0.6"}};
  std::map<std::string, std::map<std::string, double>> first;
  for (const Variant& v : variants) {
    const nlohmann::json m =
        Simulate(v.name, SceneSets(entries, 30,
                                   {"control.selection.own_leaders=1", Plans(v.plans), "control.period=0.3",
                                    "control.horizon=16", "cav.v2v_delay=" + v.delay}));
    ASSERT_FALSE(m.empty());
    EXPECT_EQ(m["cav_collisions"], 0) << v.name << m["collisions"].dump();
    EXPECT_EQ(m["fallbacks"], 0) << v.name;
    EXPECT_EQ(m["faults"]["v2v_delay_periods"], v.delay == "0" ? 0 : 2) << v.name;
    EXPECT_EQ(m["cav_predictions"]["plan"].get<int>() > 0, v.plans) << v.name;
    std::map<std::string, std::vector<double>> times;
    for (const auto& r : ReadCsv(TempRoot() / v.name / "solves.csv"))
      times[r.at("vehicle")].push_back(std::stod(r.at("time_s")));
    ASSERT_EQ(times.size(), 2u) << v.name;
    for (const auto& [cav, t] : times) {
      // Periods 1..99 (the CAVs are on the road from the first step on), each as its decimal.
      ASSERT_EQ(t.size(), 99u) << v.name << " " << cav;
      for (size_t n = 0; n < t.size(); ++n) {
        char text[16];
        std::snprintf(text, sizeof text, "%.1f", 0.3 * static_cast<double>(n + 1));
        EXPECT_EQ(t[n], std::stod(text)) << v.name << " " << cav << " " << n;
      }
    }
    first[v.name] = FirstBraking(v.name);
    ASSERT_EQ(first[v.name].size(), 2u) << v.name << ": both CAVs brake";
  }
  const std::string leader = "cav.ab.s1", follower = "cav.ab.s2";
  for (const Variant& v : variants) EXPECT_DOUBLE_EQ(first[v.name].at(leader), first["grid_0.3_plans"].at(leader));
  EXPECT_NEAR(first["grid_0.3_plans_late"].at(follower), first["grid_0.3_plans"].at(follower) + 0.6, 1e-9);
  EXPECT_LT(first["grid_0.3_plans"].at(follower), first["grid_0.3_regression_late"].at(follower));
}

}  // namespace
