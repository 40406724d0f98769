// The executor flags of `overtake sweep` (executor_options.h) and the Slurm limits' forms.
#include <gtest/gtest.h>

#include <string>

#include "experiments/sweep/executor_options.h"
#include "experiments/sweep/sweep_spec.h"

namespace {

namespace ex = overtake::experiments;

// The SweepError message of ResolveExecutor, or "" when it accepts the options.
std::string Rejection(const ex::ExecutorOptions& options) {
  try {
    ex::ResolveExecutor(options);
    return "";
  } catch (const ex::SweepError& e) {
    return e.what();
  }
}

TEST(ExecutorOptions, AnUnknownExecutorIsRejectedByName) {
  ex::ExecutorOptions o;
  o.executor = "condor";
  EXPECT_EQ(Rejection(o), "--executor condor: unknown executor; expected local, parallel or slurm");
}

TEST(ExecutorOptions, TheKnownExecutorsAreAccepted) {
  ex::ExecutorOptions o;
  EXPECT_EQ(ex::ResolveExecutor(o).kind, ex::ExecutorKind::kLocal);
  o.executor = "slurm";
  EXPECT_EQ(ex::ResolveExecutor(o).kind, ex::ExecutorKind::kSlurm);
  EXPECT_TRUE(ex::ResolveExecutor(o).program.empty());  // no --submit: sbatch is not needed
}

TEST(ExecutorOptions, AFlagOfAnotherExecutorIsAnError) {
  ex::ExecutorOptions o;
  o.submit = true;
  EXPECT_EQ(Rejection(o), "--submit: only with --executor slurm");
  o = {};
  o.executor = "parallel";
  o.time = "1:00:00";
  EXPECT_EQ(Rejection(o), "--time: only with --executor slurm");
  o = {};
  o.executor = "slurm";
  o.sshlogins = {"host1"};
  EXPECT_EQ(Rejection(o), "--sshlogin: only with --executor parallel");
  o.sshlogins.clear();
  o.sshloginfile = "nodes.txt";
  EXPECT_EQ(Rejection(o), "--sshloginfile: only with --executor parallel");
}

TEST(ExecutorOptions, JobsBelowOneAndMalformedLimitsAreRejected) {
  ex::ExecutorOptions o;
  o.jobs = 0;
  EXPECT_EQ(Rejection(o), "--jobs 0: expected an integer >= 1");
  o = {};
  o.executor = "slurm";
  o.time = "1h";
  EXPECT_NE(Rejection(o).find("--time 1h: expected Slurm's form"), std::string::npos) << Rejection(o);
  o.time = "";
  o.mem = "2GB";
  EXPECT_NE(Rejection(o).find("--mem 2GB: expected a size"), std::string::npos) << Rejection(o);
}

TEST(ExecutorOptions, SlurmThrottlesToJobsOnlyWhenJobsWasGiven) {
  ex::ExecutorOptions o;
  o.executor = "slurm";
  o.jobs = 8;  // the default, the number of cores here: no limit for the cluster
  EXPECT_EQ(ex::ResolveExecutor(o).slurm.max_running, 0);
  o.jobs_given = true;
  EXPECT_EQ(ex::ResolveExecutor(o).slurm.max_running, 8);
}

TEST(SlurmForms, TimeTakesSlurmsSixForms) {
  for (const char* ok : {"30", "30:00", "1:00:00", "2-0", "2-12:30", "1-00:00:00"}) EXPECT_TRUE(ex::IsSlurmTime(ok)) << ok;
  for (const char* bad : {"", "1h", "1:00:00:00", "-1", "1-", "a:00", "1.5"}) EXPECT_FALSE(ex::IsSlurmTime(bad)) << bad;
}

TEST(SlurmForms, MemoryIsDigitsWithAnOptionalUnit) {
  for (const char* ok : {"4000", "500M", "2G", "1T", "64K"}) EXPECT_TRUE(ex::IsSlurmMemory(ok)) << ok;
  for (const char* bad : {"", "2GB", "G", "1.5G", "-2G", "2 G"}) EXPECT_FALSE(ex::IsSlurmMemory(bad)) << bad;
}

}  // namespace
