// Bad input everywhere (README, "Bad input"): every subcommand on a missing file, a folder
// in place of a file, an unreadable file, malformed TOML or JSON, an unknown key, an
// out-of-range value and an output folder that holds other files. Each case must exit with
// the documented code (cli/exit_codes.h), print a message naming the file or field, and
// change nothing: the fixtures folder (inputs and output folders alike) is byte for byte the
// same afterwards, and no output folder is created. No case starts SUMO (a simulate case
// stops before the run), so the table runs in a few seconds.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "tests/support/run_binary.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;
namespace ts = overtake::test_support;

const std::string kDemo = OVERTAKE_SOURCE_DIR "/experiments/configs/demo.toml";
const std::string kInstance = OVERTAKE_SOURCE_DIR "/data/instances/inst-000.json";

fs::path Scratch() { return ts::ScratchFolder("overtake_bad_input"); }
fs::path Fixtures() { return Scratch() / "fixtures"; }

void Write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// An instance with one member replaced (the text of inst-000.json, `key` set to `value`).
std::string InstanceWith(const std::string& key, const std::string& value) {
  std::string text = ts::ReadTextFile(kInstance);
  const std::size_t at = text.find("\"" + key + "\":");
  const std::size_t end = text.find_first_of(",\n", at);
  return text.substr(0, at) + "\"" + key + "\": " + value + text.substr(end);
}

std::string SweepFile(const std::string& base, const std::string& body) {
  return "base = \"" + base + "\"\n" + body;
}

// Every input and output folder the cases use, written once.
void WriteFixtures() {
  const fs::path f = Fixtures();
  fs::create_directories(f / "dir");
  Write(f / "file.txt", "a file, not a folder\n");
  Write(f / "malformed.toml", "[sim\nduration = 20\n");
  Write(f / "unknown.toml", "[sim]\nno_such_key = 1\n");
  Write(f / "range.toml", "[sim]\nduration = -5\n");
  Write(f / "unreadable.toml", "[sim]\nduration = 20\n");
  ::chmod((f / "unreadable.toml").c_str(), 0);
  Write(f / "solver-unknown.toml", "[solver.bnb]\nno_such_setting = 1\n");
  Write(f / "solver-range.toml", "[solver.bnb]\nnode_limit = -1\n");
  Write(f / "malformed.json", "{ \"format\": \"overtake-miqp/1\", \n");
  // The instance format ignores members it does not know (docs/formulation.md) and requires
  // every member it knows but `id`, so a misspelled member is reported as the missing one.
  std::string misspelled = ts::ReadTextFile(kInstance);
  misspelled.replace(misspelled.find("\"horizon\""), 9, "\"horizn\"");
  Write(f / "misspelled-key.json", misspelled);
  Write(f / "range.json", InstanceWith("dt", "-0.5"));
  Write(f / "unreadable.json", ts::ReadTextFile(kInstance));
  ::chmod((f / "unreadable.json").c_str(), 0);
  Write(f / "sweep-malformed.toml", "base = \"" + kDemo + "\"\n[grid\n");
  Write(f / "sweep-unknown-top.toml", SweepFile(kDemo, "no_such_table = 1\n[grid]\n\"sim.seed\" = [1]\n"));
  Write(f / "sweep-unknown-key.toml", SweepFile(kDemo, "[grid]\n\"traffic.flw\" = [2, 4]\n"));
  Write(f / "sweep-range.toml", SweepFile(kDemo, "[grid]\n\"sim.seed\" = [1]\n[set]\n\"sim.duration\" = -5\n"));
  Write(f / "sweep-no-base.toml", SweepFile((f / "no-such.toml").string(), "[grid]\n\"sim.seed\" = [1]\n"));
  Write(f / "sweep-folder-base.toml", SweepFile((f / "dir").string(), "[grid]\n\"sim.seed\" = [1]\n"));
  Write(f / "sweep-bad-base.toml", SweepFile((f / "malformed.toml").string(), "[grid]\n\"sim.seed\" = [1]\n"));
  Write(f / "sweep-good.toml", SweepFile(kDemo, "[grid]\n\"sim.seed\" = [1]\n"));
  Write(f / "sweep-unreadable.toml", ts::ReadTextFile(f / "sweep-good.toml"));
  ::chmod((f / "sweep-unreadable.toml").c_str(), 0);
  Write(f / "other" / "notes.txt", "someone else's file\n");
  Write(f / "bad-sweep" / "sweep.json", "{ \"format\": ");
  Write(f / "unreadable-sweep" / "sweep.json", "{}\n");
  ::chmod((f / "unreadable-sweep" / "sweep.json").c_str(), 0);
  Write(f / "bad-run" / "metrics.json", "{ \"format\": ");
#ifdef OVERTAKE_TEST_EXPERIMENTS
  // A sweep folder with a file of someone else's in report/: the Slurm executor writes
  // sweep.json and the array script and runs nothing.
  const ts::BinaryRun slurm = ts::RunOvertake(
      Scratch(), "fixture_sweep",
      "sweep --executor slurm --config '" + (f / "sweep-good.toml").string() + "' --out '" + (f / "sweep").string() + "'");
  ASSERT_EQ(slurm.exit_code, 0) << slurm.err;
  Write(f / "sweep" / "report" / "notes.md", "my notes on the report\n");
#endif
}

// Every file under the fixtures with its bytes (or its mode, where it cannot be read) and
// every folder: what must be the same after each case.
std::map<std::string, std::string> Snapshot() {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(Fixtures())) {
    const std::string key = e.path().string();
    const auto mode = static_cast<unsigned>(fs::status(e.path()).permissions());
    if (e.is_directory()) {
      files[key] = "folder " + std::to_string(mode);
    } else {
      files[key] = "file " + std::to_string(mode) + " " + ts::ReadTextFile(e.path());
    }
  }
  return files;
}

// How to deny reads of a mode-000 file to the binary: nothing as a user; as root (which
// reads such files), the binary runs under setpriv without the DAC capabilities. "" with
// `*usable` false when neither works.
std::string DenyReads(bool* usable) {
  const std::string probe = "cat '" + (Fixtures() / "unreadable.toml").string() + "' > /dev/null 2>&1";
  *usable = true;
  if (std::system(probe.c_str()) != 0) return "";
  const std::string setpriv = "setpriv --bounding-set=-dac_override,-dac_read_search --";
  if (std::system((setpriv + " " + probe).c_str()) != 0) return setpriv;
  *usable = false;
  return "";
}

struct Case {
  const char* name;
  std::string args;     // shell text after the binary; {F} is the fixtures folder
  int exit_code;        // README, "Exit codes"
  std::string message;  // in stderr (or, for solve's per-instance errors, the error line)
  bool unreadable = false;  // needs a file the binary cannot read
};

std::string Expand(std::string text) {
  const std::string f = Fixtures().string();
  for (std::size_t at = text.find("{F}"); at != std::string::npos; at = text.find("{F}", at + f.size()))
    text.replace(at, 3, f);
  return text;
}

class BadInput : public ::testing::TestWithParam<Case> {
 protected:
  static void SetUpTestSuite() { WriteFixtures(); }
};

TEST_P(BadInput, ExitsWithTheDocumentedCodeNamesTheProblemAndChangesNothing) {
  const Case& c = GetParam();
  const std::string command = c.args.substr(0, c.args.find(' '));
#ifndef OVERTAKE_TEST_SIMULATE
  if (command == "simulate") GTEST_SKIP() << "this build has no simulation (SUMO not found at configure time)";
#endif
#ifndef OVERTAKE_TEST_EXPERIMENTS
  if (command == "sweep" || command == "report") GTEST_SKIP() << "this build has no sweeps";
#endif
  std::string prefix;
  if (c.unreadable) {
    bool usable = false;
    prefix = DenyReads(&usable);
    if (!usable) GTEST_SKIP() << "running as root without setpriv: a mode-000 file is readable here";
  }
  const std::map<std::string, std::string> before = Snapshot();
  const ts::BinaryRun r = ts::RunOvertake(Scratch(), c.name, Expand(c.args), prefix);
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  const std::string message = Expand(c.message);
  EXPECT_NE((r.err + r.out).find(message), std::string::npos) << "expected \"" << message << "\" in:\n" << r.err << r.out;
  EXPECT_TRUE(Snapshot() == before) << "the fixtures changed";
  EXPECT_FALSE(fs::exists(Fixtures() / "new-out"));
}

// --out for the commands that write one: a folder that must not be created.
const std::string kNewOut = " --out '{F}/new-out'";

const Case kCases[] = {
    // solve: an instance that cannot be read is a failed instance (an error line, exit 1; the
    // others are solved); a bad config or --set is a usage error (exit 2, nothing solved).
    {"solve_instance_missing", "solve '{F}/no-such.json'", 1, "{F}/no-such.json: no such file"},
    {"solve_instance_folder", "solve '{F}/dir'", 1, "{F}/dir: is a folder"},
    {"solve_instance_unreadable", "solve '{F}/unreadable.json'", 1, "{F}/unreadable.json", true},
    {"solve_instance_malformed", "solve '{F}/malformed.json'", 1, "malformed.json"},
    {"solve_instance_misspelled_key", "solve '{F}/misspelled-key.json'", 1, "horizon: expected a value, got nothing"},
    {"solve_instance_out_of_range", "solve '{F}/range.json'", 1, "dt"},
    {"solve_config_missing", "solve --config '{F}/no-such.toml' '" + kInstance + "'", 2, "{F}/no-such.toml"},
    {"solve_config_folder", "solve --config '{F}/dir' '" + kInstance + "'", 2, "{F}/dir"},
    {"solve_config_unreadable", "solve --config '{F}/unreadable.toml' '" + kInstance + "'", 2, "unreadable.toml", true},
    {"solve_config_malformed", "solve --config '{F}/malformed.toml' '" + kInstance + "'", 2, "malformed.toml"},
    {"solve_config_unknown_key", "solve --config '{F}/solver-unknown.toml' '" + kInstance + "'", 2,
     "solver.bnb.no_such_setting"},
    {"solve_config_out_of_range", "solve --config '{F}/solver-range.toml' '" + kInstance + "'", 2, "node_limit"},
    {"solve_set_malformed", "solve --set solver.bnb.node_limit '" + kInstance + "'", 2, "solver.bnb.node_limit"},
    // backends takes no input.
    {"backends_extra_argument", "backends '{F}/file.txt'", 2, "file.txt"},
    {"backends_unknown_flag", "backends --no-such-flag", 2, "--no-such-flag"},
    // simulate: every case stops before SUMO starts.
    {"simulate_config_missing", "simulate --config '{F}/no-such.toml'" + kNewOut, 2, "{F}/no-such.toml"},
    {"simulate_config_folder", "simulate --config '{F}/dir'" + kNewOut, 2, "{F}/dir"},
    {"simulate_config_unreadable", "simulate --config '{F}/unreadable.toml'" + kNewOut, 2, "unreadable.toml", true},
    {"simulate_config_malformed", "simulate --config '{F}/malformed.toml'" + kNewOut, 2, "malformed.toml"},
    {"simulate_config_unknown_key", "simulate --config '{F}/unknown.toml'" + kNewOut, 2, "sim.no_such_key"},
    {"simulate_config_out_of_range", "simulate --config '{F}/range.toml'" + kNewOut, 2, "sim.duration"},
    {"simulate_set_unknown_key", "simulate --set sim.no_such_key=1" + kNewOut, 2, "sim.no_such_key"},
    {"simulate_out_is_a_file", "simulate --config '" + kDemo + "' --out '{F}/file.txt'", 2,
     "{F}/file.txt: exists and is not a folder"},
    {"simulate_out_holds_other_files", "simulate --config '" + kDemo + "' --out '{F}/other'", 2, "holds notes.txt"},
    {"simulate_dump_folder_holds_other_files", "simulate --config '" + kDemo + "' --dump-instances '{F}/other'" + kNewOut,
     2, "holds notes.txt"},
    // sweep: every point's config is read before anything is written.
    {"sweep_config_missing", "sweep --config '{F}/no-such.toml'" + kNewOut, 2, "{F}/no-such.toml"},
    {"sweep_config_folder", "sweep --config '{F}/dir'" + kNewOut, 2, "{F}/dir"},
    {"sweep_config_unreadable", "sweep --config '{F}/sweep-unreadable.toml'" + kNewOut, 2, "sweep-unreadable.toml",
     true},
    {"sweep_config_malformed", "sweep --config '{F}/sweep-malformed.toml'" + kNewOut, 2, "sweep-malformed.toml"},
    {"sweep_unknown_top_level_key", "sweep --config '{F}/sweep-unknown-top.toml'" + kNewOut, 2, "no_such_table"},
    {"sweep_unknown_run_key", "sweep --config '{F}/sweep-unknown-key.toml'" + kNewOut, 2,
     "traffic.flw: unknown key"},
    {"sweep_out_of_range", "sweep --config '{F}/sweep-range.toml'" + kNewOut, 2, "sim.duration"},
    {"sweep_base_missing", "sweep --config '{F}/sweep-no-base.toml'" + kNewOut, 2, "{F}/no-such.toml"},
    {"sweep_base_folder", "sweep --config '{F}/sweep-folder-base.toml'" + kNewOut, 2, "{F}/dir: is a folder"},
    {"sweep_base_malformed", "sweep --config '{F}/sweep-bad-base.toml'" + kNewOut, 2, "malformed.toml"},
    {"sweep_out_is_a_file", "sweep --config '{F}/sweep-good.toml' --out '{F}/file.txt'", 2,
     "{F}/file.txt: exists and is not a folder"},
    {"sweep_out_holds_other_files", "sweep --config '{F}/sweep-good.toml' --out '{F}/other'", 2, "holds notes.txt"},
    {"sweep_sshloginfile_missing",
     "sweep --config '{F}/sweep-good.toml' --executor parallel --sshloginfile '{F}/no-such.txt'" + kNewOut, 2,
     "{F}/no-such.txt"},
    // report: a folder that is neither a sweep's nor a run's, or whose sweep.json or
    // metrics.json cannot be read; a report/ folder with someone else's file.
    {"report_folder_missing", "report '{F}/no-such'", 2, "{F}/no-such"},
    {"report_folder_is_a_file", "report '{F}/file.txt'", 2, "{F}/file.txt"},
    {"report_folder_holds_other_files", "report '{F}/other'", 2, "neither a sweep folder"},
    {"report_sweep_json_malformed", "report '{F}/bad-sweep'", 2, "sweep.json"},
    {"report_sweep_json_unreadable", "report '{F}/unreadable-sweep'", 2, "sweep.json", true},
    {"report_metrics_json_malformed", "report '{F}/bad-run'", 2, "metrics.json"},
    {"report_folder_of_a_sweep_holds_other_files", "report '{F}/sweep'", 2, "holds notes.md"},
};

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

}  // namespace
