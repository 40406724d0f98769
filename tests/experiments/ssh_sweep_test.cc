// `overtake sweep --executor parallel` over a real ssh connection: an sshd on 127.0.0.1 that this
// test starts (sshd_local.sh: its own host and user keys and configs, all in a scratch folder)
// and stops. A 2-point tiny sweep whose runs GNU parallel starts through `--sshlogin "ssh -F
// cfg host"` gives the local executor's results, and sshd's log shows the logins. Here the
// "remote" host shares this machine's filesystem, as the README's shared-folder set-up asks.
// Skipped (GTEST_SKIP, reported by CTest as skipped) where sshd or GNU parallel is missing.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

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

fs::path Scratch() { return ts::ScratchFolder("overtake_ssh"); }
fs::path ServerDir() { return Scratch() / "sshd"; }
const std::string kScript = OVERTAKE_SOURCE_DIR "/tests/experiments/sshd_local.sh";

int Shell(const std::string& command) {
  const int rc = std::system(command.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// How often sshd's log says it let the test's key in.
long AcceptedLogins(const fs::path& log) {
  const std::string text = ReadTextFile(log);
  long n = 0;
  for (std::size_t at = text.find("Accepted publickey"); at != std::string::npos; at = text.find("Accepted publickey", at + 1)) ++n;
  return n;
}

std::string WithoutTrailingNewline(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

class SshSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ts::UseOwnParallelHome(Scratch());
    if (!ts::HasGnuParallel()) {
      skip_ = "GNU parallel is not installed (Debian package parallel)";
      return;
    }
    const auto start = std::chrono::steady_clock::now();
    const fs::path err = Scratch() / "sshd-start.err";
    const int rc = Shell("bash '" + kScript + "' start '" + ServerDir().string() + "' > /dev/null 2> '" +
                         err.string() + "'");
    const double setup_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (rc == 77) skip_ = "no ssh server here: " + ReadTextFile(err);
    if (rc != 0 && rc != 77) failure_ = "sshd_local.sh start failed (" + std::to_string(rc) + "): " + ReadTextFile(err);
    if (rc == 0) std::cout << "sshd on 127.0.0.1 up in " << setup_s << " s\n";
  }
  static void TearDownTestSuite() {
    Shell("bash '" + kScript + "' stop '" + ServerDir().string() + "' > /dev/null 2>&1");
  }
  void SetUp() override {
    if (!skip_.empty()) GTEST_SKIP() << skip_;
    ASSERT_TRUE(failure_.empty()) << failure_;
  }

  // `ssh -F DIR/ssh_config overtake-sshd`: GNU parallel runs this ssh command line per job.
  static std::string Sshlogin() { return WithoutTrailingNewline(ReadTextFile(ServerDir() / "sshlogin")); }

  static inline std::string skip_;
  static inline std::string failure_;
};

BinaryRun Sweep(const std::string& name, const fs::path& sweep, const fs::path& out, const std::string& flags) {
  return ts::RunOvertake(Scratch(), name, "sweep --config '" + sweep.string() + "' --out '" + out.string() + "' " + flags);
}

TEST_F(SshSweep, GnuParallelOverSshGivesTheLocalExecutorsResults) {
  const fs::path sweep = ts::WriteTinySweep(Scratch(), "modes", "\"cav.mode\" = [\"single\", \"global\"]\n", 30);
  const fs::path local = Scratch() / "local";
  const fs::path remote = Scratch() / "remote";
  const BinaryRun l = Sweep("local", sweep, local, "--jobs 2");
  ASSERT_EQ(l.exit_code, 0) << l.err;
  const std::string login = Sshlogin();
  const long logins_before = AcceptedLogins(ServerDir() / "sshd.log");
  const BinaryRun r = Sweep("remote", sweep, remote, "--jobs 2 --executor parallel --sshlogin '" + login + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err << ReadTextFile(remote / "parallel" / "parallel.log");
  ts::ExpectSameResults(local, remote, {"mode=single", "mode=global"});

  // Each point ran through the ssh login (GNU parallel's joblog names it), with exit code 0.
  std::istringstream joblog(ReadTextFile(remote / "parallel" / "joblog"));
  std::string line;
  int entries = 0;
  while (std::getline(joblog, line)) {
    const auto e = overtake::experiments::ParseJoblogLine(line);
    if (!e) continue;
    ++entries;
    EXPECT_EQ(e->exit_code, 0) << line;
    EXPECT_EQ(e->host, login) << line;
  }
  EXPECT_EQ(entries, 2);
  // And sshd let the test's key in for them: a connection per job, besides GNU parallel's own.
  EXPECT_GE(AcceptedLogins(ServerDir() / "sshd.log") - logins_before, 2) << ReadTextFile(ServerDir() / "sshd.log");
}

}  // namespace
