// The command lines the executors hand to other programs: the point's shell line (checked
// by running it), GNU parallel's job list and argv, the Slurm array script.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "experiments/sweep/parallel_executor.h"
#include "experiments/sweep/shell_line.h"
#include "experiments/sweep/slurm_script.h"
#include "tests/experiments/fake_simulate.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;
namespace ex = overtake::experiments;
using overtake::test_support::ReadTextFile;

fs::path Scratch() { return overtake::test_support::ScratchFolder("overtake_executor_scripts"); }

TEST(ShellLine, QuotesEveryWordSoTheShellPassesItUnchanged) {
  EXPECT_EQ(ex::ShellQuote("a b"), "'a b'");
  EXPECT_EQ(ex::ShellQuote("it's"), "'it'\\''s'");
  // Run the line with /bin/sh: the fake binary writes its argv, one per line, to its stderr,
  // which the line sends to simulate.log in the point folder.
  const fs::path binary = overtake::test_support::WriteFakeSimulate(Scratch());
  ex::PointCommand c{Scratch() / "runs" / "mode=it's $HOME", "/base dir/x.toml",
                     {"cav.mode=\"it's\"", "traffic.scenario=[\"cav ab 0 10\"]"}};
  fs::create_directories(c.folder);
  const std::string line = ex::PointShellLine(c, binary);
  EXPECT_EQ(line.rfind("cd '", 0), 0u) << line;
  ASSERT_EQ(std::system(("/bin/sh -c " + ex::ShellQuote(line)).c_str()), 0) << line;
  std::string expected;
  for (const std::string& arg : c.Argv(binary)) expected += arg + "\n";
  EXPECT_EQ(ReadTextFile(c.folder / "simulate.log"), expected);
}

std::vector<ex::PointCommand> ThreeCommands() {
  std::vector<ex::PointCommand> commands;
  for (const char* id : {"flow=2", "flow=4", "flow=6"}) {
    commands.push_back({Scratch() / "sweep" / "runs" / id, "/b.toml", {std::string("traffic.flow=") + (id + 5)}});
  }
  return commands;
}

TEST(JobList, HasOneLinePerPointToRunInPointOrder) {
  const std::vector<ex::PointCommand> commands = ThreeCommands();
  const std::string list = ex::JobList(commands, {0, 2}, "/bin/overtake");
  EXPECT_EQ(list, ex::PointShellLine(commands[0], "/bin/overtake") + "\n" +
                      ex::PointShellLine(commands[2], "/bin/overtake") + "\n");
}

TEST(JobList, ParallelArgvHasTheJoblogResumeJobsAndLogins) {
  ex::ParallelSettings s{"/usr/bin/parallel", "/bin/overtake", "/s/parallel", 3, {"2/node1", ":"}, "/s/nodes"};
  const std::vector<std::string> expected = {"/usr/bin/parallel", "--joblog",      "/s/parallel/joblog",
                                             "--resume-failed",  "-j",            "3",
                                             "--sshlogin",       "2/node1",       "--sshlogin",
                                             ":",                "--sshloginfile", "/s/nodes",
                                             "-a",               "/s/parallel/jobs"};
  EXPECT_EQ(ex::ParallelArgv(s), expected);
}

TEST(SlurmScript, HasTheLimitsTheThrottleAndOneTaskPerPointToRun) {
  const std::vector<ex::PointCommand> commands = ThreeCommands();
  const std::string script =
      ex::SlurmArrayScript(commands, {1, 2}, "/bin/overtake", Scratch() / "sweep", {"1:00:00", "2G", 4});
  EXPECT_NE(script.find("#SBATCH --array=0-1%4\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --time=1:00:00\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --mem=2G\n"), std::string::npos) << script;
  EXPECT_NE(script.find("  0) " + ex::PointShellLine(commands[1], "/bin/overtake") + " ;;\n"), std::string::npos);
  EXPECT_NE(script.find("  1) " + ex::PointShellLine(commands[2], "/bin/overtake") + " ;;\n"), std::string::npos);
  EXPECT_EQ(script.find("traffic.flow=2"), std::string::npos);  // point 0 has results: not in the array
}

TEST(SlurmScript, LeavesOutTheLimitsNotGiven) {
  const std::string script = ex::SlurmArrayScript(ThreeCommands(), {0, 1, 2}, "/bin/overtake", Scratch(), {});
  EXPECT_NE(script.find("#SBATCH --array=0-2\n"), std::string::npos) << script;
  EXPECT_EQ(script.find("--time"), std::string::npos);
  EXPECT_EQ(script.find("--mem"), std::string::npos);
}

TEST(SlurmScript, ItIsRunnableByBashForEachTask) {
  // The script as a task runs it: SLURM_ARRAY_TASK_ID picks the point.
  const fs::path binary = overtake::test_support::WriteFakeSimulate(Scratch());
  std::vector<ex::PointCommand> commands = ThreeCommands();
  for (auto& c : commands) fs::create_directories(c.folder);
  const fs::path script = Scratch() / "task.sbatch";
  std::ofstream(script) << ex::SlurmArrayScript(commands, {0, 2}, binary, Scratch() / "sweep", {});
  ASSERT_EQ(std::system(("SLURM_ARRAY_TASK_ID=1 bash '" + script.string() + "'").c_str()), 0);
  EXPECT_TRUE(fs::exists(commands[2].folder / "metrics.json"));
  EXPECT_FALSE(fs::exists(commands[0].folder / "metrics.json"));
  EXPECT_NE(std::system(("SLURM_ARRAY_TASK_ID=2 bash '" + script.string() + "' 2>/dev/null").c_str()), 0);
}

}  // namespace
