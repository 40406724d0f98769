#include "experiments/sweep/point_folder.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"

namespace overtake::experiments {
namespace {

namespace fs = std::filesystem;

// The binary and the folder are left out: rebuilding the binary or moving the sweep
// folder does not invalidate results.
std::string CommandRecord(const PointCommand& command) {
  return nlohmann::json{{"base", command.base.string()}, {"set", command.sets}}.dump(2) + "\n";
}

}  // namespace

std::vector<std::string> PointCommand::Argv(const fs::path& binary) const {
  std::vector<std::string> argv = {binary.string(), "simulate", "--quiet", "--config", base.string(),
                                   "--out", folder.string()};
  for (const std::string& s : sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  return argv;
}

PointCommand MakePointCommand(const fs::path& sweep_dir, const SweepSpec& spec, const SweepPoint& point) {
  return {fs::absolute(sweep_dir / "runs" / point.id).lexically_normal(), spec.base, PointOverrides(spec, point)};
}

PointStatus ExistingResult(const PointCommand& command) {
  if (!fs::exists(command.folder / "metrics.json")) return PointStatus::kPending;
  std::ifstream in(command.folder / "point.json");
  if (!in) return PointStatus::kSkipped;
  std::stringstream text;
  text << in.rdbuf();
  return text.str() == CommandRecord(command) ? PointStatus::kSkipped : PointStatus::kStale;
}

void PreparePointFolder(const PointCommand& command) {
  fs::create_directories(command.folder);
  io::AtomicWriteFile(command.folder / "point.json", CommandRecord(command));
}

PointResult RunOutcome(const PointCommand& command, int exit_code, double wall_s) {
  PointResult r;
  r.wall_s = wall_s;
  r.exit_code = exit_code;
  const std::string log = (command.folder / "simulate.log").string();
  if (exit_code == 0 && fs::exists(command.folder / "metrics.json")) {
    r.status = PointStatus::kRan;
    r.message = log;
  } else {
    r.status = PointStatus::kFailed;
    r.message = (exit_code < 0 ? "killed by signal " + std::to_string(-exit_code)
                               : "exit code " + std::to_string(exit_code)) + ", see " + log;
  }
  return r;
}

}  // namespace overtake::experiments
