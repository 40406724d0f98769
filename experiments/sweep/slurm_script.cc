#include "experiments/sweep/slurm_script.h"

#include <sstream>

namespace overtake::experiments {
namespace {

// 'text' for bash, each ' written as '\''.
std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string SlurmArrayScript(const std::vector<PointCommand>& commands, const std::vector<std::size_t>& todo,
                             const std::filesystem::path& binary, const std::filesystem::path& sweep_dir) {
  const std::string dir = std::filesystem::absolute(sweep_dir).lexically_normal().string();
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "#SBATCH --job-name=overtake-sweep\n"
    << "#SBATCH --array=0-" << (todo.empty() ? 0 : todo.size() - 1) << "\n"
    << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --output=" << dir << "/slurm/task-%a.log\n"
    << "# One `overtake simulate` per array task; written by `overtake sweep --executor slurm`.\n"
    << "set -euo pipefail\n"
    << "case \"$SLURM_ARRAY_TASK_ID\" in\n";
  for (std::size_t k = 0; k < todo.size(); ++k) {
    const PointCommand& c = commands[todo[k]];
    s << "  " << k << ")\n    cd " << ShellQuote(c.folder.string()) << "\n    exec";
    for (const std::string& arg : c.Argv(binary)) s << " " << ShellQuote(arg);
    s << " 2> simulate.log > /dev/null ;;\n";
  }
  s << "  *) echo \"no task $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\nesac\n";
  return s.str();
}

}  // namespace overtake::experiments
