// Parsing an `overtake` command line with the exit-code table (exit_codes.h): shared by
// `overtake` and `overtake-simulate`.
#pragma once

#include <CLI/CLI.hpp>

#include "cli/exit_codes.h"

namespace overtake::cli {

// Parses argv into `app`, whose subcommands' callbacks run and exit with their own codes.
// What reaches the catch is CLI11's: app.exit prints the message (or the help, or the
// version); --help and --version give CLI11's success code, and every other parse error
// (unknown flag, missing or invalid value, a file that does not exist) is a usage error,
// whatever CLI11's own code (106, 109, ...).
inline int RunApp(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == static_cast<int>(CLI::ExitCodes::Success) ? kExitOk : kExitUsage;
  }
  return kExitOk;
}

}  // namespace overtake::cli
