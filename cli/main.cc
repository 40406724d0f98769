// overtake: the toolkit's command line.
#include <string>

#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/exit_with_parent.h"
#include "cli/run_app.h"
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
  overtake::cli::ExitWithParentIfAsked();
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
  return overtake::cli::RunApp(app, argc, argv);
}
