// One sweep at a time in a sweep folder (experiments/sweep/folder_lock.h): while another process
// holds the folder's lock, `overtake sweep` and `overtake report` refuse it (exit 2, a message
// that says so, nothing run or written); a holder killed with SIGKILL leaves no lock behind; the
// runs a sweep starts do not inherit it. No SUMO runs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "experiments/sweep/folder_lock.h"
#include "tests/experiments/sweep_results.h"
#include "tests/support/run_binary.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;
using overtake::experiments::FolderLock;
using overtake::test_support::BinaryRun;

fs::path Scratch() { return overtake::test_support::ScratchFolder("overtake_sweep_lock"); }

fs::path SweepFile() {
  return overtake::test_support::WriteTinySweep(Scratch(), "two", "\"cav.mode\" = [\"single\", \"global\"]\n", 5);
}

// A child process that takes the lock of `dir`, says so through a pipe, and sleeps.
pid_t HoldInChild(const fs::path& dir) {
  int ready[2];
  EXPECT_EQ(::pipe(ready), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(ready[0]);
    std::string why;
    const std::optional<FolderLock> lock = FolderLock::TryTake(dir, &why);
    const char ok = lock ? '1' : '0';
    (void)!::write(ready[1], &ok, 1);
    ::pause();
    ::_exit(0);
  }
  ::close(ready[1]);
  char ok = '0';
  EXPECT_EQ(::read(ready[0], &ok, 1), 1);
  ::close(ready[0]);
  EXPECT_EQ(ok, '1');
  return pid;
}

void Kill(pid_t pid) {
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

TEST(SweepLock, ASecondSweepOrReportIsRefusedWhileTheFolderIsHeld) {
  const fs::path out = Scratch() / "held";
  fs::create_directories(out);
  const pid_t holder = HoldInChild(out);
  const BinaryRun sweep = overtake::test_support::RunOvertake(
      Scratch(), "sweep", "sweep --config '" + SweepFile().string() + "' --out '" + out.string() + "' --jobs 1");
  EXPECT_EQ(sweep.exit_code, 2) << sweep.err;
  EXPECT_NE(sweep.err.find("is in use by another sweep or report (pid " + std::to_string(holder) + ")"),
            std::string::npos)
      << sweep.err;
  EXPECT_FALSE(fs::exists(out / "runs")) << "the refused sweep ran points";
  EXPECT_FALSE(fs::exists(out / "sweep.json"));
  std::ofstream(out / "sweep.json") << "{}\n";  // a sweep folder for the report
  const BinaryRun report = overtake::test_support::RunOvertake(Scratch(), "report", "report '" + out.string() + "'");
  EXPECT_EQ(report.exit_code, 2) << report.err;
  EXPECT_NE(report.err.find("is in use by another sweep or report"), std::string::npos) << report.err;
  EXPECT_FALSE(fs::exists(out / "report"));
  Kill(holder);
}

TEST(SweepLock, AHolderKilledWithSigkillLeavesNoLock) {
  const fs::path out = Scratch() / "killed";
  fs::create_directories(out);
  Kill(HoldInChild(out));
  std::string why;
  EXPECT_TRUE(FolderLock::TryTake(out, &why).has_value()) << why;
  EXPECT_TRUE(fs::exists(out / FolderLock::kFileName));  // the file stays, the lock does not
}

TEST(SweepLock, OneProcessHoldsItOnceAndAStartedProgramDoesNotInheritIt) {
  const fs::path out = Scratch() / "exec";
  fs::create_directories(out);
  std::string why;
  std::optional<FolderLock> lock = FolderLock::TryTake(out, &why);
  ASSERT_TRUE(lock.has_value()) << why;
  // flock(1) in a child that execs: it gets the lock only once this process lets go, and never
  // through an inherited descriptor (close-on-exec).
  const std::string probe = "flock -n '" + (out / FolderLock::kFileName).string() + "' true";
  EXPECT_NE(std::system(probe.c_str()), 0) << "a started program could take the held lock";
  lock.reset();
  EXPECT_EQ(std::system(probe.c_str()), 0);
}

}  // namespace
