// Sweeps that lose nothing (README, "Sweeps that lose nothing"): under the local and the GNU
// parallel executor, a run killed with SIGKILL, a run that aborts (SIGABRT, as SUMO does on a
// failed assertion) and the sweep itself killed with SIGKILL, each in the middle of a run;
// then the same sweep command again. The interrupted point is recorded as failed with its
// log while the others run on (exit 1), or, for a killed sweep, no run outlives it; the rerun
// runs only what has no results and gives every point's results once, complete, equal to an
// uninterrupted sweep's, with no temporary file left anywhere.
#include <gtest/gtest.h>

#include <signal.h>

#include <filesystem>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/run_folder.h"
#include "tests/experiments/sweep_processes.h"
#include "tests/experiments/sweep_results.h"
#include "tests/support/gnu_parallel.h"
#include "tests/support/run_binary.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;
namespace ts = overtake::test_support;
using ts::ReadTextFile;

fs::path Scratch() { return ts::ScratchFolder("overtake_sweep_interrupted"); }

const std::vector<std::string> kPoints = {"mode=single", "mode=cooperative", "mode=global"};
const char* kTarget = "mode=cooperative";  // started at once with --jobs 2

fs::path SweepFile() {
  static const fs::path file =
      ts::WriteTinySweep(Scratch(), "modes", "\"cav.mode\" = [\"single\", \"cooperative\", \"global\"]\n", 40);
  return file;
}

std::vector<std::string> SweepArgs(const fs::path& out, const std::string& executor) {
  return {"--config", SweepFile().string(), "--out", out.string(), "--jobs", "2", "--executor", executor};
}

std::string SweepShellArgs(const fs::path& out, const std::string& executor) {
  std::string text = "sweep";
  for (const std::string& a : SweepArgs(out, executor)) text += " '" + a + "'";
  return text;
}

// An uninterrupted sweep, run once for every test.
const fs::path& Reference() {
  static const fs::path out = [] {
    const fs::path dir = Scratch() / "reference";
    const ts::BinaryRun r = ts::RunOvertake(Scratch(), "reference", SweepShellArgs(dir, "local"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return dir;
  }();
  return out;
}

std::set<std::string> Entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

std::string StatusOf(const nlohmann::json& manifest, const std::string& id) {
  for (const auto& p : manifest["points"])
    if (p["id"] == id) return p["status"];
  return "absent";
}

// GNU parallel here, with a state folder of this test's own (tests/support/gnu_parallel.h).
bool HasParallel() {
  ts::UseOwnParallelHome(Scratch());
  return ts::HasGnuParallel();
}

struct Interruption {
  const char* name;
  bool whole_sweep;  // the sweep itself is killed (SIGKILL), else one run gets `signal`
  int signal;
};

class SweepInterrupted : public ::testing::TestWithParam<std::tuple<const char*, Interruption>> {};

TEST_P(SweepInterrupted, TheRerunGivesEveryResultOnceCompleteAndEqual) {
  const std::string executor = std::get<0>(GetParam());
  const Interruption cut = std::get<1>(GetParam());
  if (executor == "parallel" && !HasParallel()) GTEST_SKIP() << "GNU parallel is not installed (Debian package parallel)";
  const fs::path& reference = Reference();
  const fs::path out = Scratch() / (executor + "_" + cut.name);
  const fs::path target = out / "runs" / kTarget;

  const pid_t sweep = ts::StartSweep(SweepArgs(out, executor), Scratch() / (executor + "_" + cut.name + ".err"));
  ASSERT_GT(sweep, 0);
  // In the middle of the target's run: it is writing its CSV files, whose temporaries name
  // its pid. It is stopped there (SIGSTOP) at once, so that it cannot finish before the signal.
  pid_t writer = 0;
  ASSERT_TRUE(ts::WaitUntil([&] { return (writer = ts::WriterOfATemporary(target)) > 0; }, 120))
      << "the run of " << kTarget << " never started";
  ::kill(writer, SIGSTOP);
  const std::vector<pid_t> runs = ts::ProcessesWithArgument(target.string());
  ASSERT_EQ(runs, std::vector<pid_t>{writer}) << "the run of " << kTarget << " finished before it was stopped";
  ASSERT_FALSE(fs::exists(target / "metrics.json"));
  if (cut.whole_sweep) {
    ASSERT_EQ(::kill(sweep, SIGKILL), 0);
  } else {
    for (pid_t run : runs) ::kill(run, cut.signal);
  }
  for (pid_t run : runs) ::kill(run, SIGCONT);  // a run the sweep's death did not kill goes on
  const int code = ts::WaitForExit(sweep);

  if (cut.whole_sweep) {
    EXPECT_EQ(code, -SIGKILL);
    // No run outlives the sweep (nor GNU parallel): none would write into the rerun's folders.
    EXPECT_TRUE(ts::WaitUntil([&] { return ts::ProcessesWithArgument((out / "runs").string()).empty(); }, 10))
        << "runs of the killed sweep are still going";
    EXPECT_TRUE(ts::WaitUntil([&] { return ts::ProcessesWithArgument((out / "parallel").string()).empty(); }, 10))
        << "GNU parallel outlived the killed sweep";
    // The target's run died with the sweep, before it could finish.
    EXPECT_FALSE(fs::exists(target / "metrics.json")) << "the run of " << kTarget << " outlived the killed sweep";
  } else {
    // The interrupted point is failed, with its log; the sweep went on with the others.
    EXPECT_EQ(code, 1) << ReadTextFile(Scratch() / (executor + "_" + cut.name + ".err"));
    const nlohmann::json manifest = nlohmann::json::parse(ReadTextFile(out / "sweep.json"));
    EXPECT_EQ(StatusOf(manifest, kTarget), "failed");
    for (const auto& p : manifest["points"]) {
      if (p["id"] == kTarget) {
        const std::string message = p["message"];
        EXPECT_NE(message.find("killed by signal " + std::to_string(cut.signal)), std::string::npos) << message;
        EXPECT_NE(message.find((target / "simulate.log").string()), std::string::npos) << message;
      } else {
        EXPECT_EQ(p["status"], "ran") << p.dump();
      }
    }
    EXPECT_TRUE(fs::exists(target / "simulate.log"));
    EXPECT_FALSE(fs::exists(target / "metrics.json"));
    // What a killed run leaves: its unfinished CSV files, as temporaries.
    EXPECT_FALSE(ts::Temporaries(target).empty());
  }

  const ts::BinaryRun rerun = ts::RunOvertake(Scratch(), executor + "_" + cut.name + "_rerun", SweepShellArgs(out, executor));
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  const nlohmann::json manifest = nlohmann::json::parse(ReadTextFile(out / "sweep.json"));
  EXPECT_EQ(StatusOf(manifest, kTarget), "ran");
  for (const std::string& id : kPoints) {
    const std::string status = StatusOf(manifest, id);
    // Only what had no results is run again.
    if (!cut.whole_sweep && id != kTarget) {
      EXPECT_EQ(status, "skipped") << id;
    }
    EXPECT_TRUE(status == "ran" || status == "skipped") << id << ": " << status;
    EXPECT_EQ(Entries(out / "runs" / id), Entries(reference / "runs" / id)) << id;
  }
  EXPECT_EQ(Entries(out / "runs"), std::set<std::string>(kPoints.begin(), kPoints.end()));
  ts::ExpectSameResults(out, reference, kPoints);
  EXPECT_EQ(ts::Temporaries(out), std::vector<fs::path>{});
}

// Every file of a finished run is one the run folder's rules know (sim/run_folder.h): else a
// rerun into the folder would refuse it, or leave it there to mix with the new run's files.
TEST(RunFolder, EveryFileARunWritesIsItsOwn) {
  for (const std::string& id : kPoints) {
    for (const std::string& name : Entries(Reference() / "runs" / id)) {
      EXPECT_NE(overtake::sim::ClassifyRunFolderEntry(name), overtake::io::EntryKind::kForeign) << id << "/" << name;
    }
  }
}

const Interruption kInterruptions[] = {
    {"run_killed", false, SIGKILL},
    {"run_aborted", false, SIGABRT},
    {"sweep_killed", true, SIGKILL},
};

INSTANTIATE_TEST_SUITE_P(Executors, SweepInterrupted,
                         ::testing::Combine(::testing::Values("local", "parallel"), ::testing::ValuesIn(kInterruptions)),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param)) + "_" + std::get<1>(info.param).name;
                         });

}  // namespace
