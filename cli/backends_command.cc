// overtake backends: the registered backends, their exactness and settings.
#include <iomanip>
#include <iostream>

#include "cli/commands.h"
#include "solvers/registry.h"

namespace overtake::cli {

void AddBackendsCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("backends", "List the solver backends and their settings");
  cmd->callback([] {
    const std::string fallback = solvers::DefaultBackendName();
    for (const solvers::BackendInfo& info : solvers::ListBackends()) {
      std::cout << info.name << (info.name == fallback ? " (default)" : "") << "  [" << info.exactness << "]\n"
                << "  " << info.description << "\n";
      for (const solvers::SettingDescription& s : info.settings)
        std::cout << "    solver." << info.name << "." << std::left << std::setw(22) << s.name << " "
                  << std::setw(8) << s.type << " default " << std::setw(8) << s.default_value << "  " << s.help
                  << "\n";
    }
  });
}

}  // namespace overtake::cli
