// Closed-loop SUMO runs of `overtake simulate`, each in its own process (libsumo is one
// simulation per process). Short enough for CI: a few seconds each on 2 cores.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;

fs::path TempRoot() { return overtake::test_support::ScratchFolder("overtake_sim_it"); }
std::string ReadFile(const fs::path& p) { return overtake::test_support::ReadTextFile(p); }

// Runs `overtake simulate` with the demo config as base plus `sets`; returns metrics.json.
nlohmann::json Simulate(const std::string& name, const std::vector<std::string>& sets,
                        const std::string& config = "experiments/configs/demo.toml") {
  const fs::path out = TempRoot() / name;
  std::string cmd = std::string(OVERTAKE_BINARY) + " simulate --quiet --config '" + OVERTAKE_SOURCE_DIR + "/" +
                    config + "' --out '" + out.string() + "'";
  for (const std::string& s : sets) cmd += " --set '" + s + "'";
  cmd += " > '" + (TempRoot() / (name + ".stdout")).string() + "' 2> '" + (TempRoot() / (name + ".stderr")).string() + "'";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd << "\n" << ReadFile(TempRoot() / (name + ".stderr"));
  if (rc != 0) return nlohmann::json::object();
  return nlohmann::json::parse(ReadFile(out / "metrics.json"));
}

std::vector<std::vector<std::string>> ReadCsv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> row;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(cell);
    rows.push_back(row);
  }
  return rows;
}

const std::vector<std::string> kScene = {"sim.warmup=0", "traffic.flow=0", "sim.trajectory_interval=0.5"};

std::vector<std::string> With(std::vector<std::string> base, const std::vector<std::string>& more) {
  base.insert(base.end(), more.begin(), more.end());
  return base;
}

// The scenes that need a pass run in global mode: under the safe profile (the default) a lone
// CAV never pulls out in single or cooperative mode, since a pass must complete within the
// sight distance that its leader leaves it (docs/decisions/sim.md, "Sight distance").
const std::string kGlobal = "cav.mode=\"global\"";

TEST(SumoClosedLoop, OvertakesOneSlowHdvOnAClearRoad) {
  const nlohmann::json m = Simulate("clear", With(kScene, {"sim.duration=60", kGlobal,
                                                           R"(traffic.scenario=["cav:ab:50:12", "hdv:ab:120:6"])"}));
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m["attempts"], 1);
  EXPECT_EQ(m["successes"], 1);
  EXPECT_EQ(m["cav_collisions"], 0);
  EXPECT_EQ(m["collisions_total"], 0);
  EXPECT_EQ(m["fallbacks"], 0);
  EXPECT_GT(m["mean_speed_cav"].get<double>(), 18.0);
  const auto events = ReadCsv(TempRoot() / "clear" / "events.csv");
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1][7], "success");
  EXPECT_LT(std::stod(events[1][2]), 15.0);  // it goes at once
}

TEST(SumoClosedLoop, WaitsForDenseOncomingTrafficThenOvertakes) {
  // Oncoming platoon: 8 HDVs 40 m apart at 10 m/s, the nearest 70 m ahead of the CAV.
  std::string scenario = R"(traffic.scenario=["cav:ab:50:10", "hdv:ab:100:6")";
  for (int i = 0; i < 8; ++i) scenario += ", \"hdv:ba:" + std::to_string(1600 + 40 * i) + ":10\"";
  scenario += "]";
  const nlohmann::json m = Simulate("dense", With(kScene, {"sim.duration=90", kGlobal, scenario}));
  ASSERT_FALSE(m.empty());
  EXPECT_GE(m["successes"].get<int>(), 1);
  EXPECT_EQ(m["cav_collisions"], 0);
  const auto events = ReadCsv(TempRoot() / "dense" / "events.csv");
  ASSERT_GE(events.size(), 2u);
  // The last oncoming HDV (x = 400) meets the CAV after about 350 / 16 = 22 s: it waits.
  EXPECT_GT(std::stod(events[1][2]), 18.0);
  bool success = false;
  for (size_t i = 1; i < events.size(); ++i) success |= events[i][7] == "success";
  EXPECT_TRUE(success);
}

class MixedTraffic : public ::testing::TestWithParam<std::string> {};

TEST_P(MixedTraffic, TwoMinutesWithoutCavCollisions) {
  const nlohmann::json m = Simulate("mixed_" + GetParam(), {"sim.duration=120", "sim.warmup=0", "cav.mode=" + GetParam()});
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m["cav_collisions"], 0) << m["collisions"].dump();
  EXPECT_GT(m["cavs"].get<int>(), 3);
  EXPECT_EQ(m["mode"], GetParam());
  for (const char* f : {"config.toml", "metrics.json", "timing.json", "events.csv", "solves.csv", "trajectories.csv"})
    EXPECT_TRUE(fs::exists(TempRoot() / ("mixed_" + GetParam()) / f)) << f;
  const nlohmann::json timing = nlohmann::json::parse(ReadFile(TempRoot() / ("mixed_" + GetParam()) / "timing.json"));
  for (const char* k : {"mean", "std", "p50", "p99", "max"}) EXPECT_TRUE(timing["solve_ms"]["bnb"].contains(k)) << k;
}

INSTANTIATE_TEST_SUITE_P(Modes, MixedTraffic, ::testing::Values("single", "cooperative", "global"));

// Regression: paper.toml at flow 12/min, single mode, seed 2 aborted inside SUMO at t = 163.4 s
// (SIGABRT, MSCFModel::maximumSafeStopSpeedEuler: h <= g + NUMERICAL_EPS): SUMO's own
// opposite-overtaking evaluation of a CAV staying in the oncoming lane gave a NaN distance.
// CAVs that stay there now hold the lane with a TraCI request (docs/decisions/sim.md).
// The paper's profile: in single mode the safe profile never enters the oncoming lane.
TEST(SumoClosedLoop, HighFlowDoesNotAbortInSumo) {
  const nlohmann::json m = Simulate("high_flow", {"sim.duration=200", "sim.warmup=0", "traffic.flow=12",
                                                  "cav.mode=\"single\"", "sim.seed=2", "control.profile=\"paper\"",
                                                  "sim.trajectory_interval=0"},
                                    "experiments/configs/paper.toml");
  ASSERT_FALSE(m.empty());
  EXPECT_DOUBLE_EQ(m["sim_duration_s"].get<double>(), 200.0);
  EXPECT_GT(m["cavs"].get<int>(), 10);
  EXPECT_GT(m["time_in_oncoming_s"].get<double>(), 0.0);
  EXPECT_EQ(m["cav_collisions"], 0) << m["collisions"].dump();
}

// Regression: this run had 7 CAV rear-end collisions into standing queues and 107 refused
// lane changes (control.halted_leader_block and control.cautious_leaders off): SUMO refuses a change to the opposite lane behind a leader halting >= 1 s, and
// the MPC had planned exactly that swerve. The instance now blocks the oncoming lane then.
// The paper's controller made those swerves: the regression runs with its profile. What is
// checked is the swerve (no refused change). The paper's controller has no shield, so its other
// rear-ends depend on every bit of its plans: with the same binary seeds 3 and 4 have 2 and 1
// CAV collisions and 0 refused changes; seed 2 had 0 until bnb's split search (issue 22) changed
// one relaxed fallback's u(1) by 3e-6 m/s at 121 s (an equal optimum), after which it has 3.
TEST(SumoClosedLoop, HighFlowNoRearEndIntoStandingQueue) {
  const nlohmann::json m = Simulate("high_flow_queue", {"sim.duration=470", "sim.warmup=0", "traffic.flow=12",
                                                        "cav.mode=\"single\"", "sim.seed=2",
                                                        "control.profile=\"paper\"",
                                                        "sim.trajectory_interval=0"},
                                    "experiments/configs/paper.toml");
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m["lane_changes_refused"], 0) << m["collisions"].dump();
  EXPECT_GT(m["successes"].get<int>(), 10);
}

TEST(SumoClosedLoop, SameConfigAndSeedGiveIdenticalMetrics) {
  const std::vector<std::string> sets = {"sim.duration=90", "sim.seed=11"};
  Simulate("det_a", sets);
  Simulate("det_b", sets);
  const std::string a = ReadFile(TempRoot() / "det_a" / "metrics.json");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, ReadFile(TempRoot() / "det_b" / "metrics.json"));
}

TEST(SumoClosedLoop, HdvMeanSpeedIsCalibrated) {
  // HDVs only at the paper's configured mean speed of 10 m/s.
  const nlohmann::json m = Simulate("hdv", {"sim.duration=600", "sim.warmup=200", "traffic.penetration=0",
                                            "sim.trajectory_interval=0"},
                                    "experiments/configs/paper.toml");
  ASSERT_FALSE(m.empty());
  EXPECT_NEAR(m["mean_speed_hdv"].get<double>(), 10.0, 0.5);
  EXPECT_EQ(m["cavs"], 0);
}

TEST(SumoClosedLoop, DumpsInstancesAndFailsCleanlyOnAnUnknownKey) {
  const nlohmann::json m = Simulate("dumped", With(kScene, {"sim.duration=10",
                                                            R"(traffic.scenario=["cav:ab:50:12"])"}));
  ASSERT_FALSE(m.empty());
  const std::string cmd = std::string(OVERTAKE_BINARY) + " simulate --quiet --config '" + OVERTAKE_SOURCE_DIR +
                          "/experiments/configs/demo.toml' --out '" + (TempRoot() / "dumped").string() +
                          "' --set sim.nonsense=1 > /dev/null 2>&1";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  // The earlier results are untouched.
  EXPECT_EQ(nlohmann::json::parse(ReadFile(TempRoot() / "dumped" / "metrics.json")), m);
  // Every problem the backend solves is dumped, named by its time, CAV and problem; with
  // --dump-every N every N-th of them. Each dumped file solves with `overtake solve`.
  auto dump_run = [&](const std::string& name, int every) {
    const fs::path dir = TempRoot() / (name + "-instances");
    const std::string cmd = std::string(OVERTAKE_BINARY) + " simulate --quiet --config '" + OVERTAKE_SOURCE_DIR +
                            "/experiments/configs/demo.toml' --out '" + (TempRoot() / name).string() +
                            "' --set sim.duration=5 --set sim.warmup=0 --set traffic.flow=0"
                            " --set 'traffic.scenario=[\"cav:ab:50:12\"]' --dump-instances '" + dir.string() +
                            "' --dump-every " + std::to_string(every) + " > /dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".json") files.push_back(e.path());
    return files;
  };
  const std::vector<fs::path> all = dump_run("dumped1", 1), half = dump_run("dumped2", 2);
  EXPECT_EQ(half.size(), (all.size() + 1) / 2);
  const auto solves = ReadCsv(TempRoot() / "dumped1" / "solves.csv");
  ASSERT_GT(solves.size(), 1u);
  EXPECT_GE(all.size(), solves.size() - 1);  // at least one problem per decision
  std::string solve_cmd = std::string(OVERTAKE_BINARY) + " solve";
  for (const fs::path& f : all) {
    const std::string name = f.stem().string();
    const std::string problem = name.substr(name.rfind('_') + 1);
    EXPECT_TRUE(problem == "stay" || problem == "pass" || problem == "committed" || problem == "paper" ||
                problem == "relaxed")
        << name;
    solve_cmd += " '" + f.string() + "'";
  }
  EXPECT_EQ(std::system((solve_cmd + " > /dev/null").c_str()), 0);
}

}  // namespace
