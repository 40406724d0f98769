// The exit-code table of `overtake` (README, "Exit codes"), checked on the binary:
// 0 ok, 1 some instance or run failed, 2 usage or config error (CLI11's parse errors too).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/run_binary.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;
using overtake::test_support::BinaryRun;

fs::path Scratch() { return overtake::test_support::ScratchFolder("overtake_exit_codes"); }
BinaryRun Overtake(const std::string& name, const std::string& args) {
  return overtake::test_support::RunOvertake(Scratch(), name, args);
}
const std::string kInstance = "'" OVERTAKE_SOURCE_DIR "/data/instances/inst-000.json'";

TEST(ExitCodes, VersionPrintsTheProjectVersionAndExitsZero) {
  const BinaryRun r = Overtake("version", "--version");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("overtake " OVERTAKE_PROJECT_VERSION, 0), 0u) << r.out;
}

TEST(ExitCodes, HelpIsNoError) { EXPECT_EQ(Overtake("help", "--help").exit_code, 0); }

TEST(ExitCodes, AGoodRunIsZero) {
  const BinaryRun r = Overtake("solve", "solve " + kInstance);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"status\""), std::string::npos) << r.out;
}

TEST(ExitCodes, CLI11ParseErrorsAreUsageErrors) {
  // CLI11 itself would exit 109 (extras), 106 (validation), 108 (required) and so on.
  EXPECT_EQ(Overtake("bad_flag", "--no-such-flag").exit_code, 2);
  EXPECT_EQ(Overtake("bad_sub_flag", "solve --no-such-flag " + kInstance).exit_code, 2);
  EXPECT_EQ(Overtake("no_subcommand", "").exit_code, 2);
  EXPECT_EQ(Overtake("no_such_subcommand", "frobnicate").exit_code, 2);
  EXPECT_EQ(Overtake("bad_value", "solve --time-limit-ms soon " + kInstance).exit_code, 2);
  const BinaryRun missing = Overtake("missing_config", "solve --config /no/such/config.toml " + kInstance);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/no/such/config.toml"), std::string::npos) << missing.err;
}

TEST(ExitCodes, AConfigErrorIsTwo) {
  const BinaryRun r = Overtake("unknown_key", "solve --set solver.bnb.no_such_setting=1 " + kInstance);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no_such_setting"), std::string::npos) << r.err;
}

TEST(ExitCodes, AFailedInstanceIsOne) {
  const fs::path bad = Scratch() / "bad_instance.json";
  std::ofstream(bad) << "{}\n";
  EXPECT_EQ(Overtake("bad_instance", "solve " + kInstance + " '" + bad.string() + "'").exit_code, 1);
}

#ifdef OVERTAKE_TEST_SIMULATE
TEST(ExitCodes, SimulateWithAMissingOrBadConfigIsTwoAndWritesNothing) {
  const fs::path out = Scratch() / "never";
  EXPECT_EQ(Overtake("sim_missing", "simulate --config /no/such/run.toml --out '" + out.string() + "'").exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
  const BinaryRun r = Overtake("sim_unknown", "simulate --config '" OVERTAKE_SOURCE_DIR
                                         "/experiments/configs/demo.toml' --set sim.no_such_key=1 --out '" +
                                             out.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sim.no_such_key: unknown key"), std::string::npos) << r.err;
}
#endif

}  // namespace
