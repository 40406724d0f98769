// overtake sweep --config SWEEP.toml --out DIR [--jobs N] [--executor local|slurm]
// Runs every point of a sweep's grid as an `overtake simulate` process into DIR/runs/<id>/,
// resumably, then writes DIR/sweep.json and DIR/summary.csv (docs/experiments.md).
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.h"
#include "experiments/report/sweep_report.h"
#include "experiments/sweep/grid.h"
#include "experiments/sweep/local_executor.h"
#include "experiments/sweep/point_folder.h"
#include "experiments/sweep/point_validation.h"
#include "experiments/sweep/slurm_script.h"
#include "experiments/sweep/sweep_manifest.h"
#include "experiments/sweep/sweep_spec.h"
#include "io/atomic_file.h"

namespace overtake::cli {
namespace {

namespace fs = std::filesystem;
namespace ex = overtake::experiments;

struct SweepArgs {
  std::string config_file;
  std::string out;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string executor = "local";
};

int RunSweep(const SweepArgs& args) {
  try {
    if (args.jobs < 1) throw ex::SweepError("--jobs: must be >= 1");
    if (args.executor == "parallel") {
      throw ex::SweepError("--executor parallel: not implemented (GNU parallel is not installed); use local or slurm");
    }
    const fs::path out = args.out;
    const fs::path binary = fs::read_symlink("/proc/self/exe");
    ex::SweepManifest m;
    m.spec = ex::ReadSweepSpec(args.config_file);
    m.points = ex::ExpandGrid(m.spec.grid);
    ex::ValidatePoints(m.spec, m.points);
    m.results.assign(m.points.size(), ex::PointResult{});

    std::vector<ex::PointCommand> commands;
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      commands.push_back(ex::MakePointCommand(out, m.spec, m.points[i]));
      m.results[i].status = ex::ExistingResult(commands[i]);
      if (m.results[i].status == ex::PointStatus::kSkipped) m.results[i].message = "results already there";
      if (m.results[i].status == ex::PointStatus::kStale) {
        m.results[i].message = "results from other overrides (" + (commands[i].folder / "point.json").string() +
                               "); delete the folder to rerun";
      }
      if (m.results[i].status == ex::PointStatus::kPending) todo.push_back(i);
    }
    fs::create_directories(out);
    for (std::size_t i : todo) ex::PreparePointFolder(commands[i]);
    const fs::path manifest_path = out / "sweep.json";
    ex::WriteSweepManifest(manifest_path, m);
    std::cerr << "sweep: " << m.points.size() << " points, " << todo.size() << " to run, "
              << m.points.size() - todo.size() << " with results already\n";

    if (args.executor == "slurm") {
      fs::create_directories(out / "slurm");
      const fs::path script = out / "slurm" / "sweep.sbatch";
      io::AtomicWriteFile(script, ex::SlurmArrayScript(commands, todo, binary, out));
      std::cout << "sbatch " << script.string() << "\n# then rerun this sweep command to collect sweep.json and summary.csv\n";
      return 0;
    }
    if (args.executor != "local") throw ex::SweepError("--executor " + args.executor + ": expected local or slurm");

    std::size_t done = 0;
    const auto on_finished = [&](std::size_t i, const ex::PointResult& r) {
      m.results[i] = r;
      ex::WriteSweepManifest(manifest_path, m);
      std::cerr << "[" << ++done << "/" << todo.size() << "] " << m.points[i].id << ": " << ex::ToString(r.status)
                << " in " << r.wall_s << " s" << (r.status == ex::PointStatus::kFailed ? " (" + r.message + ")" : "")
                << "\n";
    };
    const std::vector<ex::PointResult> ran = ex::RunLocally(commands, todo, {binary, args.jobs}, on_finished);
    for (std::size_t i : todo) m.results[i] = ran[i];
    ex::WriteSweepManifest(manifest_path, m);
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
    return failures == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "overtake sweep: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", "Run a grid of simulations (one process each); resumable");
  cmd->add_option("--config", args->config_file, "Sweep file (TOML: base, [grid], [set])")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", args->out, "Sweep folder: runs/<point>/, sweep.json, summary.csv")->required();
  cmd->add_option("--jobs", args->jobs, "Simulations at a time (default: number of cores)");
  cmd->add_option("--executor", args->executor, "local (run here) or slurm (write an sbatch array script)");
  cmd->callback([args] { std::exit(RunSweep(*args)); });
}

}  // namespace overtake::cli
