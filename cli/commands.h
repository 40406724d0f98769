// The `overtake` subcommands; each Add* registers one on the app.
#pragma once

#include <CLI/CLI.hpp>

namespace overtake::cli {

void AddSolveCommand(CLI::App& app);
void AddBackendsCommand(CLI::App& app);

}  // namespace overtake::cli
