#include "experiments/sweep/slurm_script.h"

#include <fstream>
#include <regex>
#include <sstream>

#include "experiments/sweep/process.h"
#include "experiments/sweep/shell_line.h"
#include "experiments/sweep/sweep_spec.h"

namespace overtake::experiments {
namespace {

std::string Trimmed(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r\n");
  const auto end = text.find_last_not_of(" \t\r\n");
  return begin == std::string::npos ? "" : text.substr(begin, end - begin + 1);
}

}  // namespace

bool IsSlurmTime(const std::string& text) {
  static const std::regex form(R"((\d+-\d+(:\d+){0,2})|(\d+(:\d+){0,2}))");
  return std::regex_match(text, form);
}

bool IsSlurmMemory(const std::string& text) {
  static const std::regex form(R"(\d+[KMGT]?)");
  return std::regex_match(text, form);
}

std::string SlurmArrayScript(const std::vector<PointCommand>& commands, const std::vector<std::size_t>& todo,
                             const std::filesystem::path& binary, const std::filesystem::path& sweep_dir,
                             const SlurmOptions& options) {
  if (todo.empty()) throw SweepError("slurm: no points to run, no array script to write");
  const std::string dir = std::filesystem::absolute(sweep_dir).lexically_normal().string();
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "#SBATCH --job-name=overtake-sweep\n"
    << "#SBATCH --array=0-" << todo.size() - 1;
  if (options.max_running > 0) s << "%" << options.max_running;
  s << "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  if (!options.time.empty()) s << "#SBATCH --time=" << options.time << "\n";
  if (!options.mem.empty()) s << "#SBATCH --mem=" << options.mem << "\n";
  s << "#SBATCH --output=" << dir << "/slurm/task-%a.log\n"
    << "# One `overtake simulate` per array task; written by `overtake sweep --executor slurm`.\n"
    << "set -euo pipefail\n"
    << "case \"$SLURM_ARRAY_TASK_ID\" in\n";
  for (std::size_t k = 0; k < todo.size(); ++k) {
    s << "  " << k << ") " << PointShellLine(commands[todo[k]], binary) << " ;;\n";
  }
  s << "  *) echo \"no task $SLURM_ARRAY_TASK_ID\" >&2; exit 2 ;;\nesac\n";
  return s.str();
}

std::string SubmitSlurmScript(const std::filesystem::path& sbatch, const std::filesystem::path& script,
                              const std::filesystem::path& err) {
  const CapturedRun run = RunCaptured({sbatch.string(), "--parsable", script.string()}, err);
  std::ostringstream why;
  if (run.exit_code != 0) {
    std::ifstream in(err);
    why << in.rdbuf();
    throw SweepError("--submit: " + sbatch.string() + " " + script.string() + " failed (exit code " +
                     std::to_string(run.exit_code) + "): " + Trimmed(why.str()));
  }
  // --parsable prints "jobid" or "jobid;cluster".
  const std::string id = Trimmed(run.out.substr(0, run.out.find(';')));
  if (id.empty()) throw SweepError("--submit: sbatch printed no job id (see " + err.string() + ")");
  return id;
}

}  // namespace overtake::experiments
