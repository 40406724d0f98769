#include "cli/simulate_forwarder.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "cli/exit_codes.h"

namespace overtake::cli {

std::filesystem::path SimulateExecutable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return (ec ? std::filesystem::path(".") : self.parent_path()) / kSimulateExecutable;
}

void AddSimulateForwarder(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("simulate", "one closed-loop SUMO run (in " + std::string(kSimulateExecutable) +
                                                     "; `overtake simulate --help` for its options)");
  cmd->set_help_flag();      // --help belongs to overtake-simulate
  cmd->allow_extras();
  cmd->prefix_command();     // every argument after `simulate` is passed on as it is
  cmd->callback([cmd] {
    const std::filesystem::path exe = SimulateExecutable();
    std::vector<std::string> args = {exe.string(), "simulate"};
    for (const std::string& a : cmd->remaining()) args.push_back(a);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    // Only reached when the exec failed.
    std::cerr << "overtake simulate: cannot run " << exe.string() << ": " << std::strerror(errno)
              << " (this build has no simulation: SUMO was not found at configure time?)\n";
    std::exit(kExitUsage);
  });
}

}  // namespace overtake::cli
