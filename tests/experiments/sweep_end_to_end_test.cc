// A tiny sweep end to end (2 points x 20 s simulated, each an `overtake simulate` process),
// then a resumed sweep, a failing point, and the report.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/experiments/sweep_results.h"
#include "tests/support/run_binary.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;

fs::path TempRoot() { return overtake::test_support::ScratchFolder("overtake_sweep_it"); }
std::string ReadFile(const fs::path& p) { return overtake::test_support::ReadTextFile(p); }

fs::path WriteSweep(const std::string& name, const std::string& grid) {
  return overtake::test_support::WriteTinySweep(TempRoot(), name, grid, 20);
}

// The exit code; stdout and stderr in TempRoot()/<log>.out and .err.
int Overtake(const std::string& args, const std::string& log) {
  return overtake::test_support::RunOvertake(TempRoot(), log, args).exit_code;
}

TEST(SweepEndToEnd, RunsResumesAndReports) {
  const fs::path sweep = WriteSweep("two", "\"cav.mode\" = [\"single\", \"global\"]\n");
  const fs::path out = TempRoot() / "two";
  ASSERT_EQ(Overtake("sweep --config '" + sweep.string() + "' --out '" + out.string() + "' --jobs 2", "run1"), 0)
      << ReadFile(TempRoot() / "run1.err");
  EXPECT_TRUE(fs::exists(out / "runs" / "mode=single" / "metrics.json"));
  EXPECT_TRUE(fs::exists(out / "runs" / "mode=global" / "metrics.json"));
  nlohmann::json manifest = nlohmann::json::parse(ReadFile(out / "sweep.json"));
  ASSERT_EQ(manifest["points"].size(), 2u);
  EXPECT_EQ(manifest["points"][0]["status"], "ran");
  EXPECT_EQ(manifest["points"][0]["values"]["cav.mode"], "single");

  std::istringstream summary(ReadFile(out / "summary.csv"));
  std::string header, row1, row2, extra;
  std::getline(summary, header);
  std::getline(summary, row1);
  std::getline(summary, row2);
  EXPECT_FALSE(std::getline(summary, extra));
  EXPECT_EQ(header.rfind("mode,attempts_per_cav,success_ratio", 0), 0u) << header;
  EXPECT_NE(header.find("solve_p99_ms"), std::string::npos);
  EXPECT_EQ(row1.rfind("single,", 0), 0u);
  EXPECT_EQ(row2.rfind("global,", 0), 0u);

  // Resumed: nothing reruns, the results are byte for byte the same.
  const std::string metrics = ReadFile(out / "runs" / "mode=single" / "metrics.json");
  ASSERT_EQ(Overtake("sweep --config '" + sweep.string() + "' --out '" + out.string() + "'", "run2"), 0);
  manifest = nlohmann::json::parse(ReadFile(out / "sweep.json"));
  EXPECT_EQ(manifest["points"][0]["status"], "skipped");
  EXPECT_EQ(manifest["points"][1]["status"], "skipped");
  EXPECT_EQ(ReadFile(out / "runs" / "mode=single" / "metrics.json"), metrics);

  ASSERT_EQ(Overtake("report '" + out.string() + "'", "report"), 0) << ReadFile(TempRoot() / "report.err");
  EXPECT_TRUE(fs::exists(out / "report" / "report.md"));
  EXPECT_TRUE(fs::exists(out / "report" / "aggregate.csv"));
  EXPECT_TRUE(fs::exists(out / "report" / "solve_time.png"));
  EXPECT_NE(ReadFile(out / "report" / "report.md").find("| single | 1 |"), std::string::npos);

  ASSERT_EQ(Overtake("report '" + (out / "runs" / "mode=single").string() + "'", "run_report"), 0)
      << ReadFile(TempRoot() / "run_report.err");
  EXPECT_NE(ReadFile(TempRoot() / "run_report.out").find("success ratio"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "runs" / "mode=single" / "space_time.png"));
}

TEST(SweepEndToEnd, AFailingPointIsListedAndRerunWhenResumed) {
  const fs::path sweep = WriteSweep("fail", "\"cav.mode\" = [\"single\", \"global\"]\n");
  const fs::path out = TempRoot() / "fail";
  // A file no run writes in one point's folder: that run refuses the folder (exit 2) and
  // fails, the other does not.
  fs::create_directories(out / "runs" / "mode=global");
  std::ofstream(out / "runs" / "mode=global" / "notes.txt") << "in the way\n";
  const std::string args = "sweep --config '" + sweep.string() + "' --out '" + out.string() + "' --jobs 2";
  EXPECT_EQ(Overtake(args, "fail"), 1);
  const std::string err = ReadFile(TempRoot() / "fail.err");
  EXPECT_NE(err.find("mode=global: failed"), std::string::npos) << err;
  EXPECT_EQ(ReadFile(out / "runs" / "mode=global" / "notes.txt"), "in the way\n");
  EXPECT_NE(ReadFile(out / "runs" / "mode=global" / "simulate.log").find("holds notes.txt"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "runs" / "mode=single" / "metrics.json"));
  nlohmann::json manifest = nlohmann::json::parse(ReadFile(out / "sweep.json"));
  EXPECT_EQ(manifest["points"][0]["status"], "ran");
  EXPECT_EQ(manifest["points"][1]["status"], "failed");

  fs::remove(out / "runs" / "mode=global" / "notes.txt");
  EXPECT_EQ(Overtake(args, "fail2"), 0) << ReadFile(TempRoot() / "fail2.err");
  manifest = nlohmann::json::parse(ReadFile(out / "sweep.json"));
  EXPECT_EQ(manifest["points"][0]["status"], "skipped");
  EXPECT_EQ(manifest["points"][1]["status"], "ran");
}

TEST(SweepEndToEnd, AnUnknownKeyStopsTheSweepBeforeAnyRun) {
  const fs::path sweep = WriteSweep("unknown", "\"traffic.flw\" = [2, 4]\n");
  const fs::path out = TempRoot() / "unknown";
  EXPECT_EQ(Overtake("sweep --config '" + sweep.string() + "' --out '" + out.string() + "'", "unknown"), 2);
  EXPECT_NE(ReadFile(TempRoot() / "unknown.err").find("traffic.flw: unknown key"), std::string::npos)
      << ReadFile(TempRoot() / "unknown.err");
  EXPECT_FALSE(fs::exists(out / "runs"));
}

}  // namespace
