#include "experiments/sweep/shell_line.h"

namespace overtake::experiments {

std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string PointShellLine(const PointCommand& command, const std::filesystem::path& binary) {
  std::string line = "cd " + ShellQuote(command.folder.string()) + " && exec";
  for (const std::string& arg : command.Argv(binary)) line += " " + ShellQuote(arg);
  return line + " 2> simulate.log > /dev/null";
}

}  // namespace overtake::experiments
