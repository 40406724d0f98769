// `overtake sweep --executor slurm --submit` against a real single-node Slurm cluster that
// this test starts (slurm_single_node.sh: munged, slurmctld, slurmd, all state in a scratch
// folder) and stops: a 4-task array of tiny runs, collected by rerunning the sweep command,
// gives the local executor's results. Skipped (GTEST_SKIP, reported by CTest as skipped)
// where slurm-wlm or munge is missing or the daemons cannot start.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/experiments/sweep_results.h"
#include "tests/support/run_binary.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;
namespace ts = overtake::test_support;
using ts::BinaryRun;
using ts::ReadTextFile;

fs::path Scratch() { return ts::ScratchFolder("overtake_slurm"); }
fs::path ClusterDir() { return Scratch() / "cluster"; }
const std::string kScript = OVERTAKE_SOURCE_DIR "/tests/experiments/slurm_single_node.sh";

int Shell(const std::string& command) {
  const int rc = std::system(command.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

class SlurmSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto start = std::chrono::steady_clock::now();
    const fs::path err = Scratch() / "cluster-start.err";
    const int rc = Shell("bash '" + kScript + "' start '" + ClusterDir().string() + "' > /dev/null 2> '" +
                         err.string() + "'");
    setup_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (rc == 77) skip_ = "Slurm is not available here: " + ReadTextFile(err);
    if (rc != 0 && rc != 77) failure_ = "slurm_single_node.sh start failed (" + std::to_string(rc) + "): " + ReadTextFile(err);
    if (rc == 0) std::cout << "single-node Slurm cluster up in " << setup_s_ << " s\n";
  }
  static void TearDownTestSuite() {
    Shell("bash '" + kScript + "' stop '" + ClusterDir().string() + "' > /dev/null 2>&1");
  }
  void SetUp() override {
    if (!skip_.empty()) GTEST_SKIP() << skip_;
    ASSERT_TRUE(failure_.empty()) << failure_;
  }

  static std::string Env() { return "SLURM_CONF='" + (ClusterDir() / "slurm.conf").string() + "'"; }

  // Waits until the job has left the queue; false after `timeout_s`.
  static bool WaitForJob(const std::string& id, double timeout_s) {
    const auto start = std::chrono::steady_clock::now();
    const fs::path queue = Scratch() / "squeue.out";
    while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < timeout_s) {
      if (Shell(Env() + " squeue -h -j " + id + " > '" + queue.string() + "' 2>&1") == 0 &&
          ReadTextFile(queue).empty()) {
        return true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    return false;
  }

  static inline std::string skip_;
  static inline std::string failure_;
  static inline double setup_s_ = 0.0;
};

TEST_F(SlurmSweep, AFourTaskArrayGivesTheLocalExecutorsResults) {
  const fs::path sweep = ts::WriteTinySweep(
      Scratch(), "four", "\"cav.mode\" = [\"single\", \"global\"]\n\"sim.seed\" = [1, 2]\n", 10);
  const fs::path out = Scratch() / "slurm";
  const std::string args = "sweep --config '" + sweep.string() + "' --out '" + out.string() +
                           "' --executor slurm --jobs 2 --time 0:10:00 --mem 500M --submit";
  const BinaryRun submitted = ts::RunOvertake(Scratch(), "submit", args, Env());
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err << submitted.out;
  const std::string marker = "submitted Slurm array job ";
  const auto at = submitted.out.find(marker);
  ASSERT_NE(at, std::string::npos) << submitted.out;
  const std::string id = submitted.out.substr(at + marker.size(), submitted.out.find(' ', at + marker.size()) - at - marker.size());
  EXPECT_NE(submitted.out.find("(4 tasks)"), std::string::npos) << submitted.out;
  EXPECT_NE(ReadTextFile(out / "slurm" / "sweep.sbatch").find("#SBATCH --array=0-3%2\n"), std::string::npos);
  ASSERT_TRUE(WaitForJob(id, 300)) << "array job " << id << " still queued after 300 s";

  // The same command collects: nothing left to run, so nothing is submitted.
  const BinaryRun collected = ts::RunOvertake(Scratch(), "collect", args, Env());
  ASSERT_EQ(collected.exit_code, 0) << collected.err << ReadTextFile(out / "slurm" / "task-0.log");
  EXPECT_EQ(collected.out.find("submitted"), std::string::npos) << collected.out;
  const nlohmann::json manifest = nlohmann::json::parse(ReadTextFile(out / "sweep.json"));
  for (const auto& point : manifest["points"]) EXPECT_EQ(point["status"], "skipped") << point.dump();

  const fs::path local = Scratch() / "local";
  const BinaryRun l = ts::RunOvertake(
      Scratch(), "local", "sweep --config '" + sweep.string() + "' --out '" + local.string() + "' --jobs 2");
  ASSERT_EQ(l.exit_code, 0) << l.err;
  ts::ExpectSameResults(out, local, {"mode=single_seed=1", "mode=single_seed=2", "mode=global_seed=1",
                                     "mode=global_seed=2"});
}

}  // namespace
