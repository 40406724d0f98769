#include "experiments/sweep/executor_options.h"

#include "experiments/sweep/process.h"
#include "experiments/sweep/sweep_spec.h"

namespace overtake::experiments {
namespace {

ExecutorKind KindOf(const std::string& name) {
  if (name == "local") return ExecutorKind::kLocal;
  if (name == "parallel") return ExecutorKind::kParallel;
  if (name == "slurm") return ExecutorKind::kSlurm;
  throw SweepError("--executor " + name + ": unknown executor; expected local, parallel or slurm");
}

// A flag that only `owner` reads is an error with any other executor, rather than ignored.
void RequireExecutor(bool given, const std::string& flag, ExecutorKind kind, ExecutorKind owner,
                     const std::string& owner_name) {
  if (given && kind != owner) throw SweepError(flag + ": only with --executor " + owner_name);
}

// The program's path; `flag` is the flag that needs it, `package` the Debian package with it.
std::filesystem::path Require(const std::string& program, const std::string& package, const std::string& flag) {
  const auto path = FindProgram(program);
  if (!path) {
    throw SweepError(flag + ": " + program + " not found on PATH (Debian package " + package +
                     ", installed by scripts/install-deps.sh)");
  }
  return *path;
}

}  // namespace

ResolvedExecutor ResolveExecutor(const ExecutorOptions& o) {
  ResolvedExecutor r;
  r.kind = KindOf(o.executor);
  if (o.jobs < 1) throw SweepError("--jobs " + std::to_string(o.jobs) + ": expected an integer >= 1");
  RequireExecutor(!o.sshlogins.empty(), "--sshlogin", r.kind, ExecutorKind::kParallel, "parallel");
  RequireExecutor(!o.sshloginfile.empty(), "--sshloginfile", r.kind, ExecutorKind::kParallel, "parallel");
  RequireExecutor(!o.time.empty(), "--time", r.kind, ExecutorKind::kSlurm, "slurm");
  RequireExecutor(!o.mem.empty(), "--mem", r.kind, ExecutorKind::kSlurm, "slurm");
  RequireExecutor(o.submit, "--submit", r.kind, ExecutorKind::kSlurm, "slurm");
  if (!o.time.empty() && !IsSlurmTime(o.time)) {
    throw SweepError("--time " + o.time + ": expected Slurm's form M, M:S, H:M:S, D-H, D-H:M or D-H:M:S, e.g. 1:00:00");
  }
  if (!o.mem.empty() && !IsSlurmMemory(o.mem)) {
    throw SweepError("--mem " + o.mem + ": expected a size with an optional unit K, M, G or T, e.g. 2G");
  }
  if (r.kind == ExecutorKind::kParallel) r.program = Require("parallel", "parallel", "--executor parallel");
  if (r.kind == ExecutorKind::kSlurm && o.submit) r.program = Require("sbatch", "slurm-client", "--submit");
  r.slurm = {o.time, o.mem, o.jobs_given ? o.jobs : 0};
  return r;
}

}  // namespace overtake::experiments
