// `overtake simulate` in the SUMO-free `overtake` binary: SUMO (libsumo, libtraci and the ~200
// shared libraries they load) is linked into its own executable, `overtake-simulate`, next to
// `overtake`, so that the commands that never simulate (solve, backends, sweep, report) start
// without loading it. The forwarder replaces the process by `overtake-simulate simulate ARGS...`
// (execv: the same pid, stdout, stderr and exit code), so the command line stays one.
#pragma once

#include <filesystem>

#include <CLI/CLI.hpp>

namespace overtake::cli {

// The name of the simulation executable.
inline constexpr const char* kSimulateExecutable = "overtake-simulate";

// `overtake-simulate` beside the running executable (/proc/self/exe).
std::filesystem::path SimulateExecutable();

// Registers `simulate` as the forwarder: every argument after it (--help included) goes to
// overtake-simulate; a build without it is a usage error naming the path it looked for.
void AddSimulateForwarder(CLI::App& app);

}  // namespace overtake::cli
