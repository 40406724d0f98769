// SUMO's own formats for a run (`overtake simulate`): the outputs of sim.sumo_outputs, written
// by SUMO into the run folder and read back with sumo-tools (sumolib's XML reader and
// plot_trajectories.py), and run.sumocfg, which sumo accepts and which opens the run's road.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/sim/scene_runs.h"

namespace overtake::test_support {
namespace {

const std::string kTools = "/usr/share/sumo/tools";
// sumo-tools and python3-matplotlib are Debian packages for Debian's interpreter, which a
// python3 earlier on PATH (pyenv, a venv) may not see.
const std::string kPython = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
const std::string kAllOutputs = R"(sim.sumo_outputs=["fcd", "tripinfo", "collision", "statistic"])";

bool Available(const std::string& shell_test) { return std::system((shell_test + " > /dev/null 2>&1").c_str()) == 0; }

// 40 s of the demo traffic from t = 0, plus three vehicles placed near their road ends that
// arrive within the run (the others are still on the 2 km road when it ends).
std::vector<std::string> ShortRun(const std::vector<std::string>& more = {}) {
  std::vector<std::string> sets = {"sim.duration=40", "sim.warmup=0", "sim.trajectory_interval=0.1",
                                   Scenario({Hdv("ab", 1900, 10), Hdv("ba", 1850, 10), Cav(1700, 15)})};
  sets.insert(sets.end(), more.begin(), more.end());
  return sets;
}

std::set<std::string> TrajectoryVehicles(const std::string& run) {
  std::set<std::string> ids;
  for (const auto& row : ReadCsv(TempRoot() / run / "trajectories.csv")) ids.insert(row.at("vehicle"));
  return ids;
}

// What sumolib reads from a run's SUMO outputs (tests/sim/read_sumo_outputs.py).
nlohmann::json ReadWithSumolib(const std::string& run) {
  const fs::path out = TempRoot() / (run + ".sumolib.json");
  const std::string cmd = kPython + " '" + std::string(OVERTAKE_SOURCE_DIR) + "/tests/sim/read_sumo_outputs.py' '" +
                          (TempRoot() / run).string() + "' > '" + out.string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return nlohmann::json::parse(ReadTextFile(out), nullptr, false);
}

class SumoFormats : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    with_ = Simulate("outputs", ShortRun({kAllOutputs}));
    without_ = Simulate("plain", ShortRun());
  }
  static nlohmann::json with_, without_;
};
nlohmann::json SumoFormats::with_, SumoFormats::without_;

TEST_F(SumoFormats, OutputsAreWrittenBySumoIntoTheRunFolder) {
  ASSERT_FALSE(with_.empty());
  for (const char* f : {"sumo-fcd.xml", "sumo-tripinfo.xml", "sumo-collisions.xml", "sumo-statistics.xml"})
    EXPECT_TRUE(fs::exists(TempRoot() / "outputs" / f)) << f;
  for (const char* f : {"sumo-fcd.xml", "sumo-tripinfo.xml", "sumo-collisions.xml", "sumo-statistics.xml"})
    EXPECT_FALSE(fs::exists(TempRoot() / "plain" / f)) << f << " without sim.sumo_outputs";
}

TEST_F(SumoFormats, TheOutputsDoNotChangeTheRun) {
  ASSERT_FALSE(with_.empty());
  ASSERT_FALSE(without_.empty());
  EXPECT_EQ(with_, without_);
}

TEST_F(SumoFormats, SumolibFindsTheRunsVehiclesAndArrivals) {
  if (!Available("test -d " + kTools + "/sumolib")) GTEST_SKIP() << "sumo-tools (sumolib) is not installed";
  ASSERT_FALSE(with_.empty());
  const nlohmann::json read = ReadWithSumolib("outputs");
  ASSERT_TRUE(read.is_object()) << "read_sumo_outputs.py gave no JSON";
  // FCD: every step, every vehicle that trajectories.csv (sampled every step) has.
  EXPECT_EQ(read["fcd"]["steps"], 400);
  const std::set<std::string> fcd = read["fcd"]["vehicles"].get<std::set<std::string>>();
  EXPECT_EQ(fcd, TrajectoryVehicles("outputs"));
  EXPECT_GT(fcd.size(), 5u);
  // tripinfo: exactly the arrived vehicles, among them the three placed near their road end.
  const std::set<std::string> trips = read["tripinfo"].get<std::set<std::string>>();
  EXPECT_EQ(trips.size(), with_["arrived"]["ab"].get<size_t>() + with_["arrived"]["ba"].get<size_t>());
  for (const char* id : {"hdv.ab.s0", "hdv.ba.s1", "cav.ab.s2"}) EXPECT_TRUE(trips.count(id)) << id;
  EXPECT_EQ(read["collisions"], with_["collisions_total"]);
  EXPECT_EQ(read["statistic"]["inserted"].get<size_t>(), fcd.size());
}

TEST_F(SumoFormats, PlotTrajectoriesReadsTheFcd) {
  if (!Available("test -f " + kTools + "/plot_trajectories.py") || !Available(kPython + " -c 'import matplotlib'"))
    GTEST_SKIP() << "plot_trajectories.py needs sumo-tools and python3-matplotlib";
  ASSERT_FALSE(with_.empty());
  const fs::path run = TempRoot() / "outputs";
  const std::string cmd = "cd '" + run.string() + "' && MPLBACKEND=Agg " + kPython + " " + kTools +
                          "/plot_trajectories.py -t tx -o fcd-tx.png --csv-output fcd-tx.csv sumo-fcd.xml > plot.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << ReadTextFile(run / "plot.log");
  EXPECT_GT(fs::file_size(run / "fcd-tx.png"), 10000u);
  // The CSV names each vehicle in quotes on a line of its own.
  std::set<std::string> plotted;
  std::istringstream csv(ReadTextFile(run / "fcd-tx.csv"));
  for (std::string line; std::getline(csv, line);)
    if (line.size() > 2 && line.front() == '"') plotted.insert(line.substr(1, line.size() - 2));
  EXPECT_EQ(plotted, TrajectoryVehicles("outputs"));
}

TEST_F(SumoFormats, SumoAcceptsRunSumocfgWithoutTouchingTheRunsFiles) {
  ASSERT_FALSE(with_.empty());
  const fs::path run = TempRoot() / "outputs";
  const std::string cfg = ReadTextFile(run / "run.sumocfg");
  EXPECT_NE(cfg.find("<net-file value=\"network/road.net.xml\"/>"), std::string::npos) << cfg;
  EXPECT_NE(cfg.find("<end value=\"40\"/>"), std::string::npos) << cfg;
  const std::string fcd_before = ReadTextFile(run / "sumo-fcd.xml");
  // From another folder: the config's paths are relative to the config file.
  const fs::path log = TempRoot() / "sumocfg.log";
  const std::string cmd = "cd / && sumo -v -c '" + (run / "run.sumocfg").string() + "' --end 1 > '" + log.string() + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << ReadTextFile(log);
  const std::string out = ReadTextFile(log);
  EXPECT_NE(out.find("Loading net-file from '" + (run / "network" / "road.net.xml").string() + "'"), std::string::npos)
      << out;
  EXPECT_EQ(out.find("Error"), std::string::npos) << out;
  EXPECT_EQ(ReadTextFile(run / "sumo-fcd.xml"), fcd_before) << "sumo -c run.sumocfg overwrote the run's FCD file";
}

TEST(SumoOutputsConfig, AnUnknownOutputStopsTheRunNamingTheKey) {
  const fs::path err = TempRoot() / "unknown.stderr";
  const std::string cmd = std::string(OVERTAKE_BINARY) + " simulate --quiet --out '" + (TempRoot() / "unknown").string() +
                          "' --set 'sim.sumo_outputs=[\"fcd\", \"emissions\"]' > /dev/null 2> '" + err.string() + "'";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
  const std::string text = ReadTextFile(err);
  EXPECT_NE(text.find("sim.sumo_outputs: expected one of fcd | tripinfo | collision | statistic, got \"emissions\""),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace overtake::test_support
