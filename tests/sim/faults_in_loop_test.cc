// Faults in the control loop (issue 14, part 3), each a run of `overtake simulate` with one
// kind of fault injected ([faults], sim/fault_settings.h) or provoked: a backend that fails or
// runs out of time on some periods, vehicles that vanish between periods, V2V messages lost
// and late, an instance infeasible at the start of a period, lane changes that never reach
// SUMO. In each, the fault happens (its count in metrics.json is > 0), the CAV applies the
// documented fallback (the braking rule of control/controller.h when no solve has a plan),
// and no collision involving a CAV results.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/sim/scene_runs.h"

namespace {

using namespace overtake::test_support;  // scene runs (scene_runs.h)

// Mixed traffic at flow 10 with half of the vehicles CAVs, 240 s (the first 30 s unmeasured).
std::vector<std::string> Traffic(const std::string& mode) {
  return {"sim.duration=240", "sim.warmup=30", "sim.seed=3", "traffic.flow=10", "traffic.penetration=0.5",
          "cav.mode=\"" + mode + "\""};
}

std::vector<std::string> With(std::vector<std::string> sets, const std::vector<std::string>& more) {
  sets.insert(sets.end(), more.begin(), more.end());
  return sets;
}

void ExpectNoCavCollision(const nlohmann::json& m) {
  EXPECT_EQ(m.value("cav_collisions", -1), 0) << m["collisions"].dump();
}

TEST(FaultsInLoop, FailingAndTimedOutSolvesFallBackToTheBrakingRule) {
  for (const std::string mode : {"cooperative", "global"}) {
    const nlohmann::json m = Simulate("solver-faults-" + mode, With(Traffic(mode), {"faults.solver_failure=0.1",
                                                                                     "faults.solver_timeout=0.1"}));
    ASSERT_TRUE(m.contains("faults")) << mode;
    const long failures = m["faults"]["solver_failures"];
    EXPECT_GT(failures, 0) << mode;
    EXPECT_GT(m["faults"]["solver_timeouts"].get<long>(), 0) << mode;
    // A failed decision has no plan from any solve, the fallback's re-solve included: each
    // one ends in the previous plan (stage 0, while it is still feasible) or the braking rule,
    // never in a relaxed plan; a timed-out solve may still return the plan found by then (bnb
    // tries its root relaxation's plan first), so timeouts add to neither.
    const nlohmann::json& by_kind = m["fallbacks_by_kind"];
    EXPECT_GE(by_kind["brake"].get<long>() + by_kind["previous"].get<long>(), failures) << mode;
    EXPECT_LE(by_kind["relaxed"].get<long>(), m["faults"]["solver_timeouts"].get<long>()) << mode;
    ExpectNoCavCollision(m);
  }
}

TEST(FaultsInLoop, VehiclesVanishingBetweenPeriods) {
  for (const std::string mode : {"single", "cooperative", "global"}) {
    const nlohmann::json m = Simulate("removal-" + mode, With(Traffic(mode), {"faults.vehicle_removal=0.1"}));
    ASSERT_TRUE(m.contains("faults")) << mode;
    EXPECT_GT(m["faults"]["vehicles_removed"].get<long>(), 10) << mode;
    ExpectNoCavCollision(m);
  }
}

// Cooperative CAVs with 30 % of the messages lost and the rest 2 periods late. They start no
// pass here (measured: 0 attempts, as with no V2V fault at this seed with plan sharing: the
// safe profile's cooperative CAVs pass rarely); what is checked is that stale and missing
// tracks and plans cause no collision, and that the links count what they lost.
TEST(FaultsInLoop, LostAndLateV2VMessages) {
  const nlohmann::json m =
      Simulate("v2v-faults", With(Traffic("cooperative"),
                                  {"cav.v2v_loss=0.3", "cav.v2v_delay=1.0", "v2v.share_plans=true"}));
  ASSERT_TRUE(m.contains("faults"));
  const nlohmann::json& f = m["faults"];
  EXPECT_EQ(f["v2v_delay_periods"].get<long>(), 2);
  for (const char* link : {"v2v_tracks", "v2v_plans"}) {
    EXPECT_GT(f[link]["delivered"].get<long>(), 0) << link;
    EXPECT_GT(f[link]["lost"].get<long>(), 0) << link;
    // About 30 % lost (binomial over hundreds of messages: within 0.2 and 0.4).
    const double n = f[link]["delivered"].get<double>() + f[link]["lost"].get<double>();
    EXPECT_NEAR(f[link]["lost"].get<double>() / n, 0.3, 0.1) << link;
  }
  ExpectNoCavCollision(m);
}

TEST(FaultsInLoop, LaneChangesThatNeverReachSumo) {
  const nlohmann::json m = Simulate("lane-change-drops", With(Traffic("global"), {"faults.lane_change_drop=0.5"}));
  ASSERT_TRUE(m.contains("faults"));
  EXPECT_GT(m["faults"]["lane_changes_dropped"].get<long>(), 0);
  EXPECT_GT(m["attempts"].get<long>(), 0) << "no pass started: the drops were not tested in the oncoming lane";
  ExpectNoCavCollision(m);
}

// A CAV 35 m behind a slower HDV with the paper's margin M0 raised to 60 m, and an oncoming HDV
// 50 m ahead in the other lane: no plan keeps (C1) from the first step, so the paper's
// instance is infeasible from the first period on. The two stages of the fallback
// (control/controller.h): with fallback_margin_scale 0.5 the relaxed re-solve (margins 30 m)
// has a plan; with 0 the braking rule decides. Either way the CAV never reaches the HDV.
// (The paper's profile: the safe profile's stay problem keeps a stopping distance instead of
// margins, and SUMO inserts no vehicle where it could not stop.)
TEST(FaultsInLoop, InstanceInfeasibleAtTheStartOfAPeriod) {
  for (const auto& [scale, stage] : std::vector<std::pair<std::string, std::string>>{{"0.5", "1"}, {"0", "2"}}) {
    const std::string name = "infeasible-start-" + scale;
    const nlohmann::json m =
        Simulate(name, {"sim.duration=30", "sim.warmup=0", "traffic.flow=0", "cav.mode=\"global\"",
                        "control.profile=\"paper\"", "control.margins.nominal=60",
                        "control.fallback_margin_scale=" + scale,
                        "traffic.scenario=[" + Hdv("ab", 140, 8) + ", " + Hdv("ba", 1850, 10) + ", \"cav:ab:100:10\"]"});
    ExpectAllPlacedAtStart(ReadTrajectories(name), 3);
    const auto solves = ReadCsv(TempRoot() / name / "solves.csv");
    ASSERT_FALSE(solves.empty());
    EXPECT_EQ(solves.front().at("status"), "infeasible") << "the first period's instance";
    EXPECT_EQ(solves.front().at("fallback"), stage) << "1: the relaxed re-solve, 2: the braking rule";
    EXPECT_GT(m["fallbacks"].get<long>(), 0);
    ExpectNoCavCollision(m);
  }
}

}  // namespace
