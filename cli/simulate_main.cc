// overtake-simulate: `overtake simulate`, in the one executable that links SUMO
// (simulate_forwarder.h). Run as `overtake-simulate simulate ARGS...` by the forwarder, or
// directly; its messages and exit codes are those of `overtake simulate`.
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/exit_with_parent.h"
#include "cli/run_app.h"

int main(int argc, char** argv) {
  overtake::cli::ExitWithParentIfAsked();
  CLI::App app{"overtake simulate: one closed-loop SUMO run", "overtake"};
  app.require_subcommand(1);
  overtake::cli::AddSimulateCommand(app);
  return overtake::cli::RunApp(app, argc, argv);
}
