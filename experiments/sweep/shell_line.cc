#include "experiments/sweep/shell_line.h"

namespace overtake::experiments {

std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string PointShellLine(const PointCommand& command, const std::filesystem::path& binary) {
  // Appended piece by piece: GCC 12 reports a false -Wrestrict for "literal" + std::string here.
  std::string line = "cd ";
  line += ShellQuote(command.folder.string());
  line += " && exec";
  for (const std::string& arg : command.Argv(binary)) {
    line += ' ';
    line += ShellQuote(arg);
  }
  line += " 2> simulate.log > /dev/null";
  return line;
}

}  // namespace overtake::experiments
