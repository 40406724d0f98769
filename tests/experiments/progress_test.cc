// Sweep progress: the counts, ETA and duration texts, plain lines off a terminal and one
// redrawn line on it.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "experiments/sweep/progress.h"

namespace {

namespace ex = overtake::experiments;

TEST(Progress, DurationsReadAsHoursMinutesSeconds) {
  EXPECT_EQ(ex::DurationText(9.4), "9s");
  EXPECT_EQ(ex::DurationText(65), "1m05s");
  EXPECT_EQ(ex::DurationText(3725), "1h02m05s");
  EXPECT_EQ(ex::DurationText(-3), "0s");
}

TEST(Progress, TheEtaScalesTheElapsedTimeByTheRunsLeft) {
  // 3 of 12 in 60 s: 9 left at 20 s each.
  EXPECT_EQ(ex::ProgressText({12, 3, 1, 60.0}), "3/12 done, 1 failed, 1m00s elapsed, ETA 3m00s");
  EXPECT_EQ(ex::ProgressText({4, 0, 0, 5.0}), "0/4 done, 0 failed, 5s elapsed, ETA ?");
  EXPECT_EQ(ex::ProgressText({4, 4, 0, 50.0}), "4/4 done, 0 failed, 50s elapsed, ETA 0s");
}

ex::PointResult Result(ex::PointStatus status, const std::string& message) {
  ex::PointResult r;
  r.status = status;
  r.wall_s = 2.25;
  r.message = message;
  return r;
}

TEST(Progress, OffATerminalEachRunIsOnePlainLine) {
  std::ostringstream out;
  ex::SweepProgress progress(2, out, false);
  progress.Finished("flow=2", Result(ex::PointStatus::kRan, "log"));
  progress.Finished("flow=4", Result(ex::PointStatus::kFailed, "exit code 1, see x.log"));
  progress.Close();
  const std::string text = out.str();
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  EXPECT_EQ(text.find('\033'), std::string::npos) << text;
  EXPECT_NE(text.find("sweep: flow=2: ran in 2.2 s; 1/2 done, 0 failed, "), std::string::npos) << text;
  EXPECT_NE(text.find("sweep: flow=4: failed in 2.2 s (exit code 1, see x.log); 2/2 done, 1 failed, "),
            std::string::npos)
      << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
}

TEST(Progress, OnATerminalTheStatusLineIsRedrawnAndFailuresStay) {
  std::ostringstream out;
  ex::SweepProgress progress(2, out, true);
  progress.Finished("flow=2", Result(ex::PointStatus::kRan, "log"));
  EXPECT_EQ(out.str().find('\n'), std::string::npos);  // one line, redrawn in place
  EXPECT_EQ(out.str().rfind("\r\033[Ksweep: 1/2 done, 0 failed, ", 0), 0u) << out.str();
  progress.Finished("flow=4", Result(ex::PointStatus::kFailed, "exit code 1"));
  progress.Close();
  const std::string text = out.str();
  EXPECT_NE(text.find("\r\033[Ksweep: flow=4: failed in 2.2 s (exit code 1)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\r\033[Ksweep: 2/2 done, 1 failed, "), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');  // Close ends the redrawn line
}

}  // namespace
