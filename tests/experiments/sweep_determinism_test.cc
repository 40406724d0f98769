// Determinism (README, "Sweeps that lose nothing"): the same sweep file, hence the same
// configs and seeds, run with --jobs 1 and --jobs 2 under the local executor and under GNU
// parallel gives the same results in every point folder (sweep_results.h: metrics.json,
// events.csv, trajectories.csv, config.toml byte for byte; solves.csv and summary.csv but for
// their wall-clock columns).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/experiments/sweep_results.h"
#include "tests/support/gnu_parallel.h"
#include "tests/support/run_binary.h"
#include "tests/support/temp_files.h"

namespace {

namespace fs = std::filesystem;
namespace ts = overtake::test_support;

fs::path Scratch() { return ts::ScratchFolder("overtake_sweep_determinism"); }

const std::vector<std::string> kPoints = {"mode=cooperative_seed=1", "mode=cooperative_seed=3",
                                          "mode=global_seed=1", "mode=global_seed=3"};

fs::path Sweep(const std::string& name, const std::string& flags) {
  static const fs::path file = ts::WriteTinySweep(
      Scratch(), "seeds", "\"cav.mode\" = [\"cooperative\", \"global\"]\n\"sim.seed\" = [1, 3]\n", 30);
  const fs::path out = Scratch() / name;
  const ts::BinaryRun r =
      ts::RunOvertake(Scratch(), name, "sweep --config '" + file.string() + "' --out '" + out.string() + "' " + flags);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

// GNU parallel here, with a state folder of this test's own (tests/support/gnu_parallel.h).
bool HasParallel() {
  ts::UseOwnParallelHome(Scratch());
  return ts::HasGnuParallel();
}

TEST(SweepDeterminism, JobsAndExecutorsGiveTheSameResults) {
  const fs::path one = Sweep("local_jobs1", "--jobs 1");
  for (const std::string& id : kPoints) {  // every point has controller decisions to compare
    const std::string solves = ts::ReadTextFile(one / "runs" / id / "solves.csv");
    EXPECT_GT(std::count(solves.begin(), solves.end(), '\n'), 10) << id;
  }
  ts::ExpectSameResults(one, Sweep("local_jobs2", "--jobs 2"), kPoints);
  if (!HasParallel()) GTEST_SKIP() << "GNU parallel is not installed (Debian package parallel)";
  ts::ExpectSameResults(one, Sweep("parallel_jobs1", "--jobs 1 --executor parallel"), kPoints);
  ts::ExpectSameResults(one, Sweep("parallel_jobs2", "--jobs 2 --executor parallel"), kPoints);
}

}  // namespace
