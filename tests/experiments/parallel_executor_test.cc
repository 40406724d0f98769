// GNU parallel's joblog read while it grows, and the parallel executor end to end on the
// fake `overtake simulate` (skipped where GNU parallel is not installed).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "experiments/sweep/joblog.h"
#include "experiments/sweep/parallel_executor.h"
#include "experiments/sweep/process.h"
#include "tests/experiments/fake_simulate.h"
#include "tests/support/gnu_parallel.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;
namespace ex = overtake::experiments;
using overtake::test_support::ReadTextFile;

fs::path Scratch() { return overtake::test_support::ScratchFolder("overtake_parallel_executor"); }

TEST(Joblog, ParsesEntriesAndSkipsTheHeader) {
  EXPECT_FALSE(ex::ParseJoblogLine("Seq\tHost\tStarttime\tJobRuntime\tSend\tReceive\tExitval\tSignal\tCommand"));
  const auto e = ex::ParseJoblogLine("3\tnode1\t1797446943.560\t     4.082\t0\t0\t2\t0\tcd '/x' && exec y");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->seq, 3u);
  EXPECT_EQ(e->host, "node1");
  EXPECT_DOUBLE_EQ(e->runtime_s, 4.082);
  EXPECT_EQ(e->exit_code, 2);
  const auto killed = ex::ParseJoblogLine("1\t:\t1797446943.5\t1.0\t0\t0\t0\t9\tcmd");
  ASSERT_TRUE(killed);
  EXPECT_EQ(killed->exit_code, -9);
  EXPECT_FALSE(ex::ParseJoblogLine("1\t:\t1797446943.5\t1.0"));  // cut short
}

TEST(Joblog, AReaderTakesOnlyCompleteNewLines) {
  const fs::path log = Scratch() / "joblog";
  std::ofstream(log) << "Seq\tHost\tStarttime\tJobRuntime\tSend\tReceive\tExitval\tSignal\tCommand\n"
                     << "1\t:\t1.0\t0.5\t0\t0\t0\t0\ta\n2\t:\t1.0\t0.5\t0\t0";
  ex::JoblogReader reader(log, 0);
  std::vector<ex::JoblogEntry> got = reader.ReadNew();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].seq, 1u);
  std::ofstream(log, std::ios::app) << "\t1\t0\tb\n";  // the second line completed
  got = reader.ReadNew();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].seq, 2u);
  EXPECT_EQ(got[0].exit_code, 1);
  EXPECT_TRUE(reader.ReadNew().empty());
}

class ParallelExecutor : public ::testing::Test {
 protected:
  void SetUp() override {
    overtake::test_support::UseOwnParallelHome(Scratch());
    const auto program = ex::FindProgram("parallel");
    if (!program) GTEST_SKIP() << "GNU parallel is not installed (Debian package parallel)";
    settings_ = {*program, overtake::test_support::WriteFakeSimulate(Scratch()), Scratch() / "sweep" / "parallel", 2,
                 {}, ""};
  }

  // Points flow=1..3; flow=2 fails with exit code 3.
  static std::vector<ex::PointCommand> Commands() {
    std::vector<ex::PointCommand> commands;
    for (int flow = 1; flow <= 3; ++flow) {
      ex::PointCommand c{Scratch() / "sweep" / "runs" / ("flow=" + std::to_string(flow)), "/b.toml",
                         {"traffic.flow=" + std::to_string(flow)}};
      if (flow == 2) c.sets.push_back("fake.exit=3");
      fs::create_directories(c.folder);
      commands.push_back(c);
    }
    return commands;
  }

  ex::ParallelSettings settings_;
};

TEST_F(ParallelExecutor, RunsTheJobListAndReportsEachPoint) {
  const std::vector<ex::PointCommand> commands = Commands();
  std::vector<std::size_t> finished;
  const auto results =
      ex::RunWithParallel(commands, {1, 2}, settings_, [&](std::size_t i, const ex::PointResult&) { finished.push_back(i); });
  std::sort(finished.begin(), finished.end());
  EXPECT_EQ(finished, (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(results[0].status, ex::PointStatus::kPending);  // not in the job list
  EXPECT_EQ(results[1].status, ex::PointStatus::kFailed);
  EXPECT_EQ(results[1].exit_code, 3);
  EXPECT_EQ(results[2].status, ex::PointStatus::kRan) << results[2].message;
  EXPECT_FALSE(fs::exists(commands[0].folder / "metrics.json"));
  EXPECT_TRUE(fs::exists(commands[2].folder / "metrics.json"));
  EXPECT_EQ(ReadTextFile(settings_.dir / "jobs"), ex::JobList(commands, {1, 2}, settings_.binary));
  // The fake's stderr went to the point's log, as with the local executor.
  EXPECT_NE(ReadTextFile(commands[2].folder / "simulate.log").find("traffic.flow=3"), std::string::npos);

  // Rerun with another job list (only the failed point): the old joblog is set aside, so
  // that its Seq numbers are not applied to the new list.
  std::vector<ex::PointCommand> fixed = commands;
  fixed[1].sets.pop_back();  // no longer fails
  const auto rerun = ex::RunWithParallel(fixed, {1}, settings_, {});
  EXPECT_EQ(rerun[1].status, ex::PointStatus::kRan) << rerun[1].message;
  EXPECT_TRUE(fs::exists(settings_.dir / "joblog.1"));
}

TEST_F(ParallelExecutor, AProgramThatCannotRunLeavesEveryPointFailedWithTheReason) {
  settings_.program = Scratch() / "no-such-parallel";
  const auto results = ex::RunWithParallel(Commands(), {0}, settings_, {});
  EXPECT_EQ(results[0].status, ex::PointStatus::kFailed);
  EXPECT_NE(results[0].message.find("cannot start"), std::string::npos) << results[0].message;
}

}  // namespace
