// `overtake simulate --gui` under a virtual X server (Xvfb): the closed loop drives sumo-gui
// through libtraci, takes screenshots (TraCI GUI.screenshot) that show the road and the CAVs
// in their state colours, and gives the same metrics as the in-process run. Label `gui`;
// skipped with a message where xvfb-run, sumo-gui or ImageMagick is missing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/sim/scene_runs.h"

namespace overtake::test_support {
namespace {

bool OnPath(const std::string& program) {
  return std::system(("command -v " + program + " > /dev/null 2>&1").c_str()) == 0;
}

// The output of a shell command (its stdout).
std::string Output(const std::string& cmd) {
  const fs::path out = TempRoot() / "command.out";
  std::system((cmd + " > '" + out.string() + "' 2>/dev/null").c_str());
  return ReadTextFile(out);
}

// The number of pixels of colour #RRGGBB in an image (ImageMagick's histogram).
long Pixels(const fs::path& image, const std::string& hex) {
  const std::string histogram = Output("convert '" + image.string() + "' -format %c histogram:info:-");
  for (std::istringstream in(histogram); !in.eof();) {
    std::string line;
    std::getline(in, line);
    if (line.find(hex) != std::string::npos) return std::stol(line.substr(0, line.find(':')));
  }
  return 0;
}

// 12 s of the demo traffic with a CAV placed behind a slow HDV on a clear road (global mode):
// it passes the HDV within the run, so the screenshots show it in both lanes.
constexpr int kSeconds = 12;
const std::vector<std::string> kRun = {"sim.duration=" + std::to_string(kSeconds), "sim.warmup=0",
                                       "cav.mode=\"global\"", Scenario({Cav(300, 12), Hdv("ab", 370, 6)})};
const std::string kOwnLane = "#56B4E9", kOncomingLane = "#E69F00";  // sim/cav_colours.h

class SumoGui : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* program : {"xvfb-run", "sumo-gui", "convert", "identify"})
      if (!OnPath(program))
        GTEST_SKIP() << program << " is not installed (Debian packages xvfb, sumo, imagemagick): the GUI test is skipped";
  }
};

fs::path Screenshot(const fs::path& run, int second) {
  char name[64];
  std::snprintf(name, sizeof(name), "screenshot_%07.1fs.png", static_cast<double>(second));
  return run / "gui" / name;
}

TEST_F(SumoGui, WatchedRunShowsTheRoadAndColouredCavsAndGivesTheSameMetrics) {
  const fs::path run = TempRoot() / "gui";
  const fs::path err = TempRoot() / "gui.stderr";
  std::string cmd = "xvfb-run -a -s '-screen 0 1280x1024x24' " + std::string(OVERTAKE_BINARY) +
                    " simulate --quiet --gui --gui-delay 0 --screenshot-every 1 --config '" + OVERTAKE_SOURCE_DIR +
                    "/experiments/configs/demo.toml' --out '" + run.string() + "'";
  for (const std::string& s : kRun) cmd += " --set '" + s + "'";
  cmd += " > /dev/null 2> '" + err.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << ReadTextFile(err) << ReadTextFile(run / "sumo-gui.log");

  // One screenshot per simulated second but the last (sumo-gui closes before drawing it), none blank.
  for (int t = 1; t < kSeconds; ++t) {
    const fs::path image = Screenshot(run, t);
    ASSERT_TRUE(fs::exists(image)) << image << "\n" << ReadTextFile(run / "sumo-gui.log");
    const std::string info = Output("identify -format '%w %h %k' '" + image.string() + "'");
    std::istringstream in(info);
    long width = 0, height = 0, colours = 0;
    in >> width >> height >> colours;
    EXPECT_GT(width, 1000) << info;
    EXPECT_GT(height, 200) << info;
    EXPECT_GT(colours, 2) << image << " is blank (" << info << ")";
  }

  // The pass of the placed CAV (events.csv): orange while it is in the oncoming lane, sky blue
  // and no orange once it is back and no other attempt runs.
  const auto events = ReadCsv(run / "events.csv");
  ASSERT_FALSE(events.empty());
  const double start = std::stod(events[0].at("start_s")), end = std::stod(events[0].at("end_s"));
  auto running = [&](double t) {
    for (const auto& e : events)
      if (std::stod(e.at("start_s")) - 0.5 <= t && t <= std::stod(e.at("end_s")) + 0.5) return true;
    return false;
  };
  const int during = static_cast<int>(std::floor(start + 0.5)) + 1;
  ASSERT_LT(during, end) << "the pass is too short to be on a screenshot";
  EXPECT_GT(Pixels(Screenshot(run, during), kOncomingLane), 0) << Screenshot(run, during);
  int after = static_cast<int>(std::ceil(end + 0.5));
  while (after < kSeconds && running(after)) ++after;
  ASSERT_LT(after, kSeconds) << "no screenshot after the pass";
  EXPECT_EQ(Pixels(Screenshot(run, after), kOncomingLane), 0) << Screenshot(run, after);
  EXPECT_GT(Pixels(Screenshot(run, after), kOwnLane), 0) << Screenshot(run, after);

  // The same loop: the in-process run of the same config has the same metrics.
  const nlohmann::json headless = Simulate("headless", kRun);
  ASSERT_FALSE(headless.empty());
  EXPECT_EQ(nlohmann::json::parse(ReadTextFile(run / "metrics.json")), headless);
  EXPECT_EQ(nlohmann::json::parse(ReadTextFile(run / "timing.json"))["gui"], true);
}

TEST_F(SumoGui, SumoGuiOpensTheRunsConfig) {
  const nlohmann::json m = Simulate("for_config", {"sim.duration=5"});
  ASSERT_FALSE(m.empty());
  const fs::path log = TempRoot() / "sumo-gui-c.log";
  const std::string cmd = "cd / && xvfb-run -a sumo-gui -c '" + (TempRoot() / "for_config" / "run.sumocfg").string() +
                          "' --start --quit-on-end --end 2 > '" + log.string() + "' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << ReadTextFile(log);
  EXPECT_EQ(ReadTextFile(log).find("Error"), std::string::npos) << ReadTextFile(log);
}

TEST(SumoGuiWithoutDisplay, FailsWithAClearMessage) {
  const fs::path err = TempRoot() / "nodisplay.stderr";
  const std::string cmd = "env -u DISPLAY " + std::string(OVERTAKE_BINARY) + " simulate --quiet --gui --out '" +
                          (TempRoot() / "nodisplay").string() + "' --set sim.duration=1 > /dev/null 2> '" + err.string() + "'";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_NE(ReadTextFile(err).find("--gui: no X display (DISPLAY is not set)"), std::string::npos) << ReadTextFile(err);
}

}  // namespace
}  // namespace overtake::test_support
