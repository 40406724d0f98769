// overtake backends: the registered backends, their exactness and settings (a choice setting
// with its options).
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
      for (const solvers::SettingDescription& s : info.settings) {
        std::cout << "    solver." << info.name << "." << std::left << std::setw(22) << s.name << " "
                  << std::setw(8) << s.type << " default " << std::setw(8) << s.default_value << "  " << s.help
                  << "\n";
        // A choice: one line per option, its name as a config writes it and what it does.
        for (const auto& option : s.options)
          std::cout << "        " << std::setw(10) << option.name << " " << option.help << "\n";
      }
    }
  });
}

}  // namespace overtake::cli
