// overtake simulate --config FILE [--set key=value ...] --out DIR
//                   [--dump-instances DIR2 [--dump-every N]] [--quiet]
//                   [--gui [--gui-delay MS] [--screenshot-every S]]
// One closed-loop SUMO run (docs/simulation.md); prints the metrics.json text on stdout.
// --gui runs the same loop in sumo-gui (through libtraci instead of libsumo) to watch it.
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "config/config.h"
#include "io/output_folder.h"
#include "sim/run.h"
#include "solvers/settings.h"

namespace overtake::cli {
namespace {

struct SimulateArgs {
  std::string config_file;
  std::vector<std::string> sets;
  std::string out;
  std::string dump_instances;
  int dump_every = 1;
  bool quiet = false;
  bool gui = false;
  double gui_delay_ms = sim::GuiOptions().delay_ms;
  double screenshot_every = 0.0;
};

// Prints the error (on a new line: a progress line may be open) and returns `code`.
int Failed(const std::exception& e, int code) {
  std::cerr << "\novertake simulate: " << e.what() << "\n";
  return code;
}

int RunSimulate(const SimulateArgs& args) {
  try {
    config::Config config = args.config_file.empty() ? config::Config() : config::Config::FromFile(args.config_file);
    for (const std::string& s : args.sets) config.Set(s);
    if (args.dump_every < 1) throw config::ConfigError("--dump-every: must be >= 1");
    if (!(args.gui_delay_ms >= 0)) throw config::ConfigError("--gui-delay: expected milliseconds >= 0");
    if (!(args.screenshot_every >= 0)) throw config::ConfigError("--screenshot-every: expected seconds >= 0");
    if (!args.gui && args.screenshot_every > 0) throw config::ConfigError("--screenshot-every: needs --gui");
    sim::RunOptions options;
    options.out = args.out;
    options.dump_instances = args.dump_instances;
    options.dump_every = args.dump_every;
    options.progress = !args.quiet;
    options.gui.on = args.gui;
    options.gui.delay_ms = args.gui_delay_ms;
    options.gui.screenshot_every = args.screenshot_every;
    const sim::RunSummary summary = sim::RunSimulation(config, options);
    std::cout << summary.metrics_json << std::flush;
    std::cerr << "simulate: " << summary.simulated_s << " s simulated in " << summary.wall_s
              << " s wall (real-time factor " << (summary.wall_s > 0 ? summary.simulated_s / summary.wall_s : 0.0)
              << "x); results in " << args.out << "\n";
    return kExitOk;
  } catch (const config::ConfigError& e) {  // a bad key or value in the config or a --set
    return Failed(e, kExitUsage);
  } catch (const solvers::SettingsError& e) {  // a bad backend name or backend setting
    return Failed(e, kExitUsage);
  } catch (const io::OutputFolderError& e) {  // --out or --dump-instances holds other files
    return Failed(e, kExitUsage);
  } catch (const std::exception& e) {  // the run itself failed (SUMO, netconvert, I/O)
    return Failed(e, kExitFailed);
  }
}

}  // namespace

void AddSimulateCommand(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* cmd = app.add_subcommand("simulate", "Run one closed-loop SUMO simulation; metrics.json on stdout");
  cmd->add_option("--config", args->config_file, "TOML run configuration")->check(CLI::ExistingFile);
  cmd->add_option("--set", args->sets, "Override a config key: a.b=value (repeatable)")->allow_extra_args(false);
  cmd->add_option("--out", args->out, "Run folder for the results")->required();
  cmd->add_option("--dump-instances", args->dump_instances, "Write the MPC instances (overtake-miqp/1) to this folder");
  cmd->add_option("--dump-every", args->dump_every, "With --dump-instances: every N-th instance (default 1)");
  cmd->add_flag("--quiet", args->quiet, "No progress line on stderr");
  cmd->add_flag("--gui", args->gui,
                "Watch the run in sumo-gui (the same loop over TraCI; CAVs coloured: sky blue own lane, "
                "orange oncoming lane, vermillion fallback)");
  cmd->add_option("--gui-delay", args->gui_delay_ms,
                  "With --gui: wall milliseconds between steps (default 100: real time at 0.1 s steps)");
  cmd->add_option("--screenshot-every", args->screenshot_every,
                  "With --gui: a screenshot every S simulated seconds into DIR/gui/");
  cmd->callback([args] { std::exit(RunSimulate(*args)); });
}

}  // namespace overtake::cli
