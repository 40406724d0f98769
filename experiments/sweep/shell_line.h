// A sweep point's run as one POSIX shell command line, for the executors that hand command
// lines to another program (GNU parallel's job list, the Slurm array script):
//   cd 'FOLDER' && exec 'BINARY' 'simulate' '--quiet' ... 2> simulate.log > /dev/null
// It runs the argv of PointCommand::Argv with the redirections of the local executor.
#pragma once

#include <filesystem>
#include <string>

#include "experiments/sweep/point_folder.h"

namespace overtake::experiments {

// 'text' for a POSIX shell, each ' written as '\''.
std::string ShellQuote(const std::string& text);

// The command line above; every word quoted, so paths and TOML strings pass unchanged.
std::string PointShellLine(const PointCommand& command, const std::filesystem::path& binary);

}  // namespace overtake::experiments
