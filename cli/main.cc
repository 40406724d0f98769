// overtake: the toolkit's command line.
#include <CLI/CLI.hpp>

#include "cli/commands.h"

int main(int argc, char** argv) {
  CLI::App app{"overtake: cooperative bidirectional overtaking MI-MPC toolkit"};
  app.require_subcommand(1);
  overtake::cli::AddSolveCommand(app);
  overtake::cli::AddBackendsCommand(app);
#ifdef OVERTAKE_WITH_SIM
  overtake::cli::AddSimulateCommand(app);
#endif
#ifdef OVERTAKE_WITH_EXPERIMENTS
  overtake::cli::AddSweepCommand(app);
  overtake::cli::AddReportCommand(app);
#endif
  CLI11_PARSE(app, argc, argv);
  return 0;
}
