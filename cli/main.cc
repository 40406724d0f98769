// overtake: the toolkit's command line.
#include <string>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "cli/simulate_forwarder.h"
#include "cli/version.h"

namespace {

// "overtake 0.1.0 (git f8357b3)", or without the commit when the build was configured
// outside a git checkout.
std::string VersionText() {
  std::string text = std::string("overtake ") + overtake::cli::kProjectVersion;
  if (*overtake::cli::kGitCommit != '\0') text += std::string(" (git ") + overtake::cli::kGitCommit + ")";
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"overtake: cooperative bidirectional overtaking MI-MPC toolkit"};
  app.set_version_flag("--version", VersionText());
  app.require_subcommand(1);
  overtake::cli::AddSolveCommand(app);
  overtake::cli::AddBackendsCommand(app);
#ifdef OVERTAKE_WITH_SIM
  overtake::cli::AddSimulateForwarder(app);  // runs overtake-simulate, which links SUMO
#endif
#ifdef OVERTAKE_WITH_EXPERIMENTS
  overtake::cli::AddSweepCommand(app);
  overtake::cli::AddReportCommand(app);
#endif
  // Each subcommand's callback exits with its own code; what reaches the catch is CLI11's.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // app.exit prints the message (or the help, or the version). --help and --version give
    // CLI11's success code; every other parse error (unknown flag, missing or invalid value,
    // a file that does not exist) is a usage error, whatever CLI11's own code (106, 109, ...).
    const int code = app.exit(e);
    return code == static_cast<int>(CLI::ExitCodes::Success) ? overtake::cli::kExitOk : overtake::cli::kExitUsage;
  }
  return overtake::cli::kExitOk;
}
