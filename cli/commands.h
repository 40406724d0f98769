// The `overtake` subcommands; each Add* registers one on the app.
#pragma once

#include <CLI/CLI.hpp>

namespace overtake::cli {

void AddSolveCommand(CLI::App& app);
void AddBackendsCommand(CLI::App& app);
void AddSimulateCommand(CLI::App& app);  // in overtake_sim_cli (sim/CMakeLists.txt), run by overtake-simulate
void AddSweepCommand(CLI::App& app);     // sweep_command.cc, with overtake_experiments
void AddReportCommand(CLI::App& app);    // report_command.cc, with overtake_experiments

}  // namespace overtake::cli
