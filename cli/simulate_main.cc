// overtake-simulate: `overtake simulate`, in the one executable that links SUMO
// (simulate_forwarder.h). Run as `overtake-simulate simulate ARGS...` by the forwarder, or
// directly; its messages and exit codes are those of `overtake simulate`.
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/exit_codes.h"

int main(int argc, char** argv) {
  CLI::App app{"overtake simulate: one closed-loop SUMO run", "overtake"};
  app.require_subcommand(1);
  overtake::cli::AddSimulateCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == static_cast<int>(CLI::ExitCodes::Success) ? overtake::cli::kExitOk : overtake::cli::kExitUsage;
  }
  return overtake::cli::kExitOk;
}
