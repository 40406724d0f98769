// The SUMO options of a run (sim/sumo_options.h), SUMO's own outputs (sim/sumo_outputs.h,
// `sim.sumo_outputs`) and the run.sumocfg text, without SUMO.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "config/config.h"
#include "sim/gui_settings.h"
#include "sim/settings.h"
#include "sim/sumo_options.h"
#include "sim/sumo_outputs.h"

namespace overtake::sim {
namespace {

// The value after `flag` in "--name value" pairs, or "<absent>".
std::string Value(const std::vector<std::string>& args, const std::string& flag) {
  for (size_t i = 0; i + 1 < args.size(); i += 2)
    if (args[i] == flag) return args[i + 1];
  return "<absent>";
}

SimulationSettings Read(const std::vector<std::string>& sets) {
  config::Config c;
  for (const std::string& s : sets) c.Set(s);
  return SettingsFromConfig(c);
}

TEST(SumoOutputs, DefaultIsNone) {
  const SimulationSettings s = Read({});
  EXPECT_TRUE(s.run.sumo_outputs.empty());
  const auto args = SumoArguments(s, "run/network/road.net.xml", "run/network/vehicles.add.xml", "run");
  for (const SumoOutputFile& f : kSumoOutputFiles) EXPECT_EQ(Value(args, f.option), "<absent>") << f.option;
}

TEST(SumoOutputs, EachNameAddsItsSumoOptionIntoTheRunFolder) {
  const SimulationSettings s = Read({R"(sim.sumo_outputs=["statistic", "fcd", "tripinfo", "collision", "fcd"])"});
  ASSERT_EQ(s.run.sumo_outputs.size(), 4u);  // "fcd" twice is one output
  const auto args = SumoArguments(s, "net.xml", "add.xml", "out/r1");
  EXPECT_EQ(Value(args, "--fcd-output"), "out/r1/sumo-fcd.xml");
  EXPECT_EQ(Value(args, "--tripinfo-output"), "out/r1/sumo-tripinfo.xml");
  EXPECT_EQ(Value(args, "--collision-output"), "out/r1/sumo-collisions.xml");
  EXPECT_EQ(Value(args, "--statistic-output"), "out/r1/sumo-statistics.xml");
  EXPECT_EQ(SumoOutputFileName(SumoOutput::kTripinfo), "sumo-tripinfo.xml");
}

TEST(SumoOutputs, UnknownNameIsAConfigErrorNamingTheKeyAndTheOptions) {
  try {
    Read({R"(sim.sumo_outputs=["fcd", "trajectories"])"});
    FAIL() << "expected a ConfigError";
  } catch (const config::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sim.sumo_outputs"), std::string::npos) << what;
    EXPECT_NE(what.find("fcd | tripinfo | collision | statistic"), std::string::npos) << what;
    EXPECT_NE(what.find("\"trajectories\""), std::string::npos) << what;
  }
  EXPECT_THROW(Read({"sim.sumo_outputs=\"fcd\""}), config::ConfigError);  // a string, not an array
}

// The options every run started SUMO with before run.sumocfg existed: the in-process run must not change.
TEST(SumoArguments, TheRunsOptionsInOrder) {
  const SimulationSettings s = Read({"sim.seed=7"});
  const std::vector<std::string> expected = {
      "--net-file", "n.xml", "--additional-files", "a.xml", "--step-length", "0.100000", "--seed", "7",
      "--collision.action", "remove", "--collision.mingap-factor", "0", "--collision.check-junctions", "true",
      "--time-to-teleport", "120.000000", "--lanechange.duration", "0", "--no-step-log", "true",
      "--no-warnings", "true", "--duration-log.disable", "true", "--error-log", "r/sumo-errors.log",
      "--begin", "0"};
  EXPECT_EQ(SumoArguments(s, "n.xml", "a.xml", "r"), expected);
}

TEST(SumoArguments, SsmCrossCheckWritesIntoTheRunFolder) {
  const auto args = SumoArguments(Read({"sim.sumo_ssm=true"}), "n.xml", "a.xml", "r");
  EXPECT_EQ(Value(args, "--device.ssm.file"), "r/sumo-ssm.xml");
}

TEST(SumoConfig, FilesRelativeToTheRunFolderOutputsOnlyInAComment) {
  const SimulationSettings s = Read({R"(sim.sumo_outputs=["fcd"])", "sim.seed=3"});
  const auto args = SumoArguments(s, "/x/run/network/road.net.xml", "/x/run/network/vehicles.add.xml", "/x/run");
  const std::string xml = SumoConfigXml(args, "/x/run", 180);
  EXPECT_NE(xml.find("<configuration>"), std::string::npos);
  EXPECT_NE(xml.find("    <net-file value=\"network/road.net.xml\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("    <additional-files value=\"network/vehicles.add.xml\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("    <step-length value=\"0.100000\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("    <seed value=\"3\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("    <begin value=\"0\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("    <end value=\"180\"/>"), std::string::npos) << xml;
  // Written files: after the comment opener, never as options.
  const size_t comment = xml.find("<!-- Files the run wrote");
  ASSERT_NE(comment, std::string::npos) << xml;
  EXPECT_GT(xml.find("<fcd-output value=\"sumo-fcd.xml\"/>"), comment) << xml;
  EXPECT_GT(xml.find("<error-log value=\"sumo-errors.log\"/>"), comment) << xml;
  EXPECT_LT(xml.find("-->", comment), xml.find("</configuration>"));
  // Options whose names merely look like files stay options.
  EXPECT_LT(xml.find("    <no-step-log value=\"true\"/>"), comment) << xml;
}

TEST(SumoConfig, RelativeRunFolderAndEscaping) {
  const std::string xml =
      SumoConfigXml({"--net-file", "out/a&b/network/road.net.xml", "--collision.action", "<warn>"}, "out/a&b", 1.5);
  EXPECT_NE(xml.find("<net-file value=\"network/road.net.xml\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<collision.action value=\"&lt;warn&gt;\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<end value=\"1.5\"/>"), std::string::npos) << xml;
  EXPECT_EQ(xml.find("Files the run wrote"), std::string::npos) << xml;  // none
}

TEST(SumoConfig, RejectsWhatIsNotANameValuePair) {
  EXPECT_THROW(SumoConfigXml({"--net-file"}, "r", 1), std::invalid_argument);
  EXPECT_THROW(SumoConfigXml({"-n", "net.xml"}, "r", 1), std::invalid_argument);
}

TEST(GuiSettings, SumoGuiStartsAtOnceOnTheRunsView) {
  GuiOptions gui;
  gui.delay_ms = 0;
  const auto args = GuiArguments(gui, 40123, "run/gui-settings.xml");
  EXPECT_EQ(Value(args, "--remote-port"), "40123");
  EXPECT_EQ(Value(args, "--start"), "true");
  EXPECT_EQ(Value(args, "--quit-on-end"), "true");
  EXPECT_EQ(Value(args, "--delay"), "0");
  EXPECT_EQ(Value(args, "--gui-settings-file"), "run/gui-settings.xml");
  EXPECT_EQ(Value(GuiArguments(GuiOptions(), 1, "g.xml"), "--delay"), "100");  // real time at 0.1 s steps
  const std::string xml = GuiSettingsXml();
  EXPECT_NE(xml.find("vehicle_exaggeration=\"8\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("widthExaggeration=\"6\""), std::string::npos) << xml;
}

}  // namespace
}  // namespace overtake::sim
