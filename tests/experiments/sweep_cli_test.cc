// `overtake sweep` flags that are rejected before anything is written (exit 2, the output
// folder not created), and the Slurm script written without submitting it. No SUMO runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/experiments/sweep_results.h"
#include "tests/support/run_binary.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;
using overtake::test_support::BinaryRun;
using overtake::test_support::ReadTextFile;

fs::path Scratch() { return overtake::test_support::ScratchFolder("overtake_sweep_cli"); }

fs::path SweepFile() {
  return overtake::test_support::WriteTinySweep(Scratch(), "two", "\"cav.mode\" = [\"single\", \"global\"]\n", 5);
}

// `overtake sweep --config two.toml --out OUT <flags>`, OUT = Scratch()/<name>.
BinaryRun Sweep(const std::string& name, const std::string& flags, const std::string& env = "") {
  return overtake::test_support::RunOvertake(
      Scratch(), name, "sweep --config '" + SweepFile().string() + "' --out '" + (Scratch() / name).string() + "' " + flags,
      env);
}

// Exit code 2, the message on stderr, and no output folder.
void ExpectRejected(const std::string& name, const std::string& flags, const std::string& message,
                    const std::string& env = "") {
  const BinaryRun r = Sweep(name, flags, env);
  EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << flags << ": " << r.err;
  EXPECT_FALSE(fs::exists(Scratch() / name)) << flags << " wrote its output folder";
}

TEST(SweepCli, RejectedFlagsWriteNothing) {
  ExpectRejected("unknown", "--executor condor", "--executor condor: unknown executor; expected local, parallel or slurm");
  ExpectRejected("submit_local", "--submit", "--submit: only with --executor slurm");
  ExpectRejected("ssh_slurm", "--executor slurm --sshlogin node1", "--sshlogin: only with --executor parallel");
  ExpectRejected("bad_time", "--executor slurm --time 1h", "--time 1h: expected Slurm's form");
  ExpectRejected("bad_mem", "--executor slurm --mem 2GB", "--mem 2GB: expected a size");
  ExpectRejected("no_jobs", "--jobs 0", "--jobs 0: expected an integer >= 1");
  ExpectRejected("no_parallel", "--executor parallel", "--executor parallel: parallel not found on PATH",
                 "PATH=/nonexistent");
  ExpectRejected("no_sbatch", "--executor slurm --submit", "--submit: sbatch not found on PATH", "PATH=/nonexistent");
  ExpectRejected("no_loginfile", "--executor parallel --sshloginfile /no/such/nodes", "/no/such/nodes");
}

TEST(SweepCli, SlurmWritesTheArrayScriptWithItsLimits) {
  const BinaryRun r = Sweep("slurm", "--executor slurm --jobs 1 --time 0:10:00 --mem 1G");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path script = Scratch() / "slurm" / "slurm" / "sweep.sbatch";
  EXPECT_NE(r.out.find("sbatch " + script.string()), std::string::npos) << r.out;
  const std::string text = ReadTextFile(script);
  EXPECT_NE(text.find("#SBATCH --array=0-1%1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("#SBATCH --time=0:10:00\n"), std::string::npos) << text;
  EXPECT_NE(text.find("#SBATCH --mem=1G\n"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(Scratch() / "slurm" / "runs" / "mode=single" / "metrics.json"));  // nothing ran
}

}  // namespace
