// overtake sweep --config SWEEP.toml --out DIR [--jobs N] [--executor local|parallel|slurm]
//                [--sshlogin LOGIN ...] [--sshloginfile FILE] [--time T] [--mem M] [--submit]
// Runs every point of a sweep's grid as an `overtake simulate` process into DIR/runs/<id>/,
// resumably, then writes DIR/sweep.json and DIR/summary.csv (docs/experiments.md).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "experiments/report/sweep_report.h"
#include "experiments/sweep/executor_options.h"
#include "experiments/sweep/folder_lock.h"
#include "experiments/sweep/local_executor.h"
#include "experiments/sweep/parallel_executor.h"
#include "experiments/sweep/progress.h"
#include "experiments/sweep/slurm_script.h"
#include "experiments/sweep/sweep_plan.h"
#include "io/atomic_file.h"

namespace overtake::cli {
namespace {

namespace fs = std::filesystem;
namespace ex = overtake::experiments;

struct SweepArgs {
  std::string config_file;
  std::string out;
  ex::ExecutorOptions executor;
};

// Runs the points still to run, here or with GNU parallel, updating sweep.json and the
// progress line after each.
void RunPoints(const ex::ResolvedExecutor& executor, const SweepArgs& args, const fs::path& binary,
               ex::SweepPlan& plan) {
  const fs::path out = args.out;
  ex::SweepManifest& m = plan.manifest;
  ex::SweepProgress progress(plan.todo.size(), std::cerr, ::isatty(STDERR_FILENO) == 1);
  const auto on_finished = [&](std::size_t i, const ex::PointResult& r) {
    m.results[i] = r;
    ex::WriteSweepManifest(out / "sweep.json", m);
    progress.Finished(m.points[i].id, r);
  };
  std::vector<ex::PointResult> ran;
  if (executor.kind == ex::ExecutorKind::kParallel) {
    const ex::ParallelSettings settings{executor.program,         binary, out / "parallel", args.executor.jobs,
                                        args.executor.sshlogins, args.executor.sshloginfile};
    ran = ex::RunWithParallel(plan.commands, plan.todo, settings, on_finished);
  } else {
    ran = ex::RunLocally(plan.commands, plan.todo, {binary, args.executor.jobs}, on_finished);
  }
  progress.Close();
  for (std::size_t i : plan.todo) m.results[i] = ran[i];
}

// Writes the Slurm array script for the points still to run and, with --submit, submits it.
void WriteSlurmArray(const ex::ResolvedExecutor& executor, const fs::path& out, const fs::path& binary,
                     const ex::SweepPlan& plan) {
  fs::create_directories(out / "slurm");
  const fs::path script = out / "slurm" / "sweep.sbatch";
  io::AtomicWriteFile(script, ex::SlurmArrayScript(plan.commands, plan.todo, binary, out, executor.slurm));
  if (executor.program.empty()) {
    std::cout << "sbatch " << script.string() << "\n";
  } else {
    const std::string id = ex::SubmitSlurmScript(executor.program, script, out / "slurm" / "sbatch.err");
    std::cout << "submitted Slurm array job " << id << " (" << plan.todo.size() << " tasks): " << script.string()
              << "\n";
  }
  std::cout << "# when the array has finished, rerun this sweep command to collect sweep.json and summary.csv\n";
}

// sweep.json and summary.csv from the points' folders, and the points without results.
int CollectSweep(const ex::SweepPlan& plan, const fs::path& out) {
  const ex::SweepManifest& m = plan.manifest;
  ex::WriteSweepManifest(out / "sweep.json", m);
  const int rows = ex::WriteSweepSummary(out);
  int failures = 0;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const ex::PointStatus s = m.results[i].status;
    if (s == ex::PointStatus::kFailed || s == ex::PointStatus::kStale) {
      if (failures++ == 0) std::cerr << "sweep: points without results:\n";
      std::cerr << "  " << m.points[i].id << ": " << ex::ToString(s) << ", " << m.results[i].message << "\n";
    }
  }
  std::cerr << "sweep: " << rows << " of " << m.points.size() << " points in " << (out / "summary.csv").string()
            << "\n";
  return failures == 0 ? kExitOk : kExitFailed;
}

int RunSweep(const SweepArgs& args) {
  const fs::path out = args.out;
  ex::ResolvedExecutor executor;
  ex::SweepPlan plan;
  std::optional<ex::FolderLock> lock;
  try {  // Usage and config errors: found before anything is written.
    executor = ex::ResolveExecutor(args.executor);
    plan = ex::PlanSweep(args.config_file, out);
    // One sweep at a time in a folder: planned again under the lock, so that what another
    // sweep finished meanwhile counts.
    fs::create_directories(out);
    std::string why;
    lock = ex::FolderLock::TryTake(out, &why);
    if (!lock) throw std::runtime_error(why);
    plan = ex::PlanSweep(args.config_file, out);
  } catch (const std::exception& e) {
    std::cerr << "overtake sweep: " << e.what() << "\n";
    return kExitUsage;
  }
  try {
    const fs::path binary = fs::read_symlink("/proc/self/exe");
    ex::PrepareSweepFolder(plan, out);
    const std::size_t n = plan.manifest.points.size();
    std::cerr << "sweep: " << n << " points, " << plan.todo.size() << " to run, " << n - plan.todo.size()
              << " with results already\n";
    if (executor.kind == ex::ExecutorKind::kSlurm && !plan.todo.empty()) {
      WriteSlurmArray(executor, out, binary, plan);
      return kExitOk;
    }
    RunPoints(executor, args, binary, plan);
    return CollectSweep(plan, out);
  } catch (const std::exception& e) {
    std::cerr << "overtake sweep: " << e.what() << "\n";
    return kExitFailed;
  }
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  args->executor.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  CLI::App* cmd = app.add_subcommand("sweep", "Run a grid of simulations (one process each); resumable");
  cmd->add_option("--config", args->config_file, "Sweep file (TOML: base, [grid], [set])")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "Sweep folder: runs/<point>/, sweep.json, summary.csv")->required();
  CLI::Option* jobs = cmd->add_option(
      "--jobs", args->executor.jobs,
      "Runs at a time (local: default the number of cores; parallel: per machine; slurm: the array's %N limit)");
  cmd->add_option("--executor", args->executor.executor,
                  "local (run here), parallel (GNU parallel, here or over ssh) or slurm (sbatch array script)");
  cmd->add_option("--sshlogin", args->executor.sshlogins,
                  "parallel: run jobs on this machine too, as GNU parallel takes it ([N/]user@host, ':' = here)")
      ->allow_extra_args(false);
  cmd->add_option("--sshloginfile", args->executor.sshloginfile, "parallel: a file of --sshlogin lines")
      ->check(CLI::ExistingFile);
  cmd->add_option("--time", args->executor.time, "slurm: time limit per run (sbatch --time, e.g. 1:00:00)");
  cmd->add_option("--mem", args->executor.mem, "slurm: memory per run (sbatch --mem, e.g. 2G)");
  cmd->add_flag("--submit", args->executor.submit, "slurm: submit the array script with sbatch");
  cmd->callback([args, jobs] {
    args->executor.jobs_given = jobs->count() > 0;
    std::exit(RunSweep(*args));
  });
}

}  // namespace overtake::cli
