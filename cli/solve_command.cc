// overtake solve [--backend NAME] [--config FILE] [--set key=value ...] INSTANCE...
// One overtake-solution/1 JSON object per line on stdout, in input order.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "config/config.h"
#include "formulation/instance_io.h"
#include "solvers/backend_from_config.h"

namespace overtake::cli {
namespace {

struct SolveArgs {
  std::string backend;
  std::string config_file;
  std::vector<std::string> sets;
  std::vector<std::string> instances;
  double time_limit_ms = 0.0;
};

// The JSON Lines go to the original stdout; while backends run, file descriptor 1 points
// at stderr, so that a solver library printing to stdout (Ipopt with print_level > 0)
// cannot corrupt them.
class SolutionStream {
 public:
  SolutionStream() : out_(fdopen(dup(STDOUT_FILENO), "w")) {
    std::fflush(stdout);
    dup2(STDERR_FILENO, STDOUT_FILENO);
  }
  ~SolutionStream() {
    if (out_ != nullptr) std::fclose(out_);
  }
  SolutionStream(const SolutionStream&) = delete;
  SolutionStream& operator=(const SolutionStream&) = delete;

  void WriteLine(const std::string& line) {
    FILE* out = out_ != nullptr ? out_ : stderr;
    std::fputs(line.c_str(), out);
    std::fputc('\n', out);
    std::fflush(out);
  }

 private:
  FILE* out_;
};

int RunSolve(const SolveArgs& args) {
  std::unique_ptr<solvers::Backend> backend;
  try {
    config::Config config = args.config_file.empty() ? config::Config() : config::Config::FromFile(args.config_file);
    for (const std::string& s : args.sets) config.Set(s);
    backend = solvers::BackendFromConfig(config, args.backend);
    config.RequireAllKnown();
  } catch (const std::exception& e) {
    std::cerr << "overtake solve: " << e.what() << "\n";
    return kExitUsage;
  }
  solvers::SolveOptions options;
  if (args.time_limit_ms > 0) options.time_limit_ms = args.time_limit_ms;
  int failures = 0;
  SolutionStream output;
  for (const std::string& path : args.instances) {
    solvers::Solution solution;
    try {
      const formulation::Instance instance = formulation::ReadInstanceFile(path);
      solution = backend->Solve(instance, options);
    } catch (const formulation::InstanceError& e) {
      solution.backend = std::string(backend->name());
      solution.message = e.what();
      std::cerr << "overtake solve: " << e.what() << "\n";
    }
    if (solution.status == solvers::Status::kError) ++failures;
    output.WriteLine(solvers::SolutionToJson(solution, path).dump());
  }
  return failures == 0 ? kExitOk : kExitFailed;
}

}  // namespace

void AddSolveCommand(CLI::App& app) {
  auto args = std::make_shared<SolveArgs>();
  CLI::App* cmd = app.add_subcommand("solve", "Solve overtake-miqp/1 instances; JSON Lines of solutions on stdout");
  cmd->add_option("--backend", args->backend, "Backend name (default: solver.backend, else the fastest exact one)");
  cmd->add_option("--config", args->config_file, "TOML config with [solver] and [solver.<backend>] tables")
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", args->sets, "Override a config key: solver.<backend>.<field>=value")->allow_extra_args(false);
  cmd->add_option("--time-limit-ms", args->time_limit_ms, "Per-instance wall-time limit, ms (tightens the backend's)");
  cmd->add_option("instances", args->instances, "Instance files (overtake-miqp/1 JSON)")->required();
  cmd->callback([args] { std::exit(RunSolve(*args)); });
}

}  // namespace overtake::cli
