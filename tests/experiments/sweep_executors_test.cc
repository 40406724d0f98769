// The GNU parallel executor end to end: a tiny sweep (3 points, 60 s simulated each) run by
// the local executor and by GNU parallel gives the same results; a resumed parallel sweep
// runs nothing; a failing point is listed with exit code 1 while the others' results stay.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "experiments/sweep/joblog.h"
#include "tests/experiments/sweep_results.h"
#include "tests/support/gnu_parallel.h"
#include "tests/support/run_binary.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;
namespace ts = overtake::test_support;
using ts::BinaryRun;
using ts::ReadTextFile;

fs::path Scratch() { return ts::ScratchFolder("overtake_sweep_executors"); }

const char* kModes = "\"cav.mode\" = [\"single\", \"cooperative\", \"global\"]\n";

BinaryRun Sweep(const std::string& name, const fs::path& sweep, const fs::path& out, const std::string& flags) {
  return ts::RunOvertake(Scratch(), name, "sweep --config '" + sweep.string() + "' --out '" + out.string() + "' " + flags);
}

// GNU parallel here, with a state folder of this test's own (tests/support/gnu_parallel.h).
bool HasParallel() {
  ts::UseOwnParallelHome(Scratch());
  return ts::HasGnuParallel();
}

TEST(SweepExecutors, GnuParallelGivesTheLocalExecutorsResults) {
  if (!HasParallel()) GTEST_SKIP() << "GNU parallel is not installed (Debian package parallel)";
  const fs::path sweep = ts::WriteTinySweep(Scratch(), "modes", kModes, 60);
  const fs::path local = Scratch() / "local";
  const fs::path parallel = Scratch() / "parallel";
  const BinaryRun l = Sweep("local", sweep, local, "--jobs 2");
  ASSERT_EQ(l.exit_code, 0) << l.err;
  // --sshlogin ':' is this machine, as GNU parallel reads it: the flag reaches parallel.
  const BinaryRun p = Sweep("parallel", sweep, parallel, "--jobs 2 --executor parallel --sshlogin :");
  ASSERT_EQ(p.exit_code, 0) << p.err << ReadTextFile(parallel / "parallel" / "parallel.log");
  ts::ExpectSameResults(local, parallel, {"mode=single", "mode=cooperative", "mode=global"});

  // Progress: plain lines (stderr is a file here), the last one with every run done.
  EXPECT_NE(p.err.find("3/3 done, 0 failed, "), std::string::npos) << p.err;
  EXPECT_EQ(p.err.find('\r'), std::string::npos);
  // GNU parallel's joblog: one entry per point, each with exit code 0, run on ':'.
  std::istringstream joblog(ReadTextFile(parallel / "parallel" / "joblog"));
  std::string line;
  int entries = 0;
  while (std::getline(joblog, line)) {
    const auto e = overtake::experiments::ParseJoblogLine(line);
    if (!e) continue;
    ++entries;
    EXPECT_EQ(e->exit_code, 0) << line;
    EXPECT_EQ(e->host, ":") << line;
  }
  EXPECT_EQ(entries, 3);
  const nlohmann::json manifest = nlohmann::json::parse(ReadTextFile(parallel / "sweep.json"));
  for (const auto& point : manifest["points"]) EXPECT_EQ(point["status"], "ran") << point.dump();

  // Resumed: every point skipped, the results untouched.
  const std::string metrics = ReadTextFile(parallel / "runs" / "mode=global" / "metrics.json");
  const BinaryRun again = Sweep("parallel_again", sweep, parallel, "--jobs 2 --executor parallel");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("0 to run, 3 with results already"), std::string::npos) << again.err;
  EXPECT_EQ(ReadTextFile(parallel / "runs" / "mode=global" / "metrics.json"), metrics);
}

TEST(SweepExecutors, AFailingPointUnderGnuParallelIsListedAndTheOthersStay) {
  if (!HasParallel()) GTEST_SKIP() << "GNU parallel is not installed (Debian package parallel)";
  const fs::path sweep = ts::WriteTinySweep(Scratch(), "fail", "\"cav.mode\" = [\"single\", \"global\"]\n", 10);
  const fs::path out = Scratch() / "fail";
  // A file no run writes in one point's folder: that run refuses the folder (exit 2) and
  // fails, the other does not.
  fs::create_directories(out / "runs" / "mode=global");
  std::ofstream(out / "runs" / "mode=global" / "notes.txt") << "in the way\n";
  const BinaryRun r = Sweep("fail", sweep, out, "--jobs 2 --executor parallel");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("mode=global: failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2/2 done, 1 failed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out / "runs" / "mode=single" / "metrics.json"));
  const nlohmann::json manifest = nlohmann::json::parse(ReadTextFile(out / "sweep.json"));
  EXPECT_EQ(manifest["points"][0]["status"], "ran");
  EXPECT_EQ(manifest["points"][1]["status"], "failed");
}

}  // namespace
