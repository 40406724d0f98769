// overtake report DIR
// A sweep folder (sweep.json): summary.csv, report/aggregate.csv, figures, report/report.md.
// A run folder (metrics.json): a text summary and the space-time plot (docs/experiments.md).
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "experiments/report/run_report.h"
#include "experiments/report/sweep_report.h"
#include "experiments/sweep/folder_lock.h"

namespace overtake::cli {
namespace {

namespace fs = std::filesystem;
namespace ex = overtake::experiments;

struct ReportArgs {
  std::string dir;
  std::string direction = "ab";
};

int ReportSweep(const fs::path& dir) {
  const ex::SweepReportSummary s = ex::WriteSweepReport(dir);
  std::cout << "report: " << s.rows << " of " << s.points << " points; " << s.report_md.string() << "\n";
  for (const std::string& f : s.figures) std::cout << "  " << f << "\n";
  for (const std::string& p : s.problems) std::cerr << "  missing: " << p << "\n";
  return s.rows > 0 ? kExitOk : kExitFailed;
}

int ReportRun(const fs::path& dir, const std::string& direction) {
  std::cout << ex::RunSummaryText(dir);
  std::string why;
  const std::string png = ex::DrawSpaceTime(dir, {ex::FindSpaceTimeScript(), direction}, &why);
  if (png.empty()) {
    std::cerr << "report: no space-time plot: " << why << "\n";
    return kExitFailed;
  }
  std::cout << "  space-time plot: " << png << "\n";
  return kExitOk;
}

int RunReport(const ReportArgs& args) {
  try {
    const fs::path dir = args.dir;
    if (!fs::exists(dir)) throw std::runtime_error(args.dir + ": no such folder");
    if (!fs::is_directory(dir)) throw std::runtime_error(args.dir + ": not a folder (expected a sweep or run folder)");
    if (fs::exists(dir / "sweep.json")) {
      std::string why;  // not while a sweep writes the folder (experiments/sweep/folder_lock.h)
      const std::optional<ex::FolderLock> lock = ex::FolderLock::TryTakeToRead(dir, &why);
      if (!lock) {
        std::cerr << "overtake report: " << why << "\n";
        return kExitUsage;
      }
      return ReportSweep(dir);
    }
    if (fs::exists(dir / "metrics.json")) return ReportRun(dir, args.direction);
    std::cerr << "overtake report: " << args.dir << ": neither a sweep folder (sweep.json) nor a run folder (metrics.json)\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "overtake report: " << e.what() << "\n";
    return kExitUsage;
  }
}

}  // namespace

void AddReportCommand(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report", "Figures and a summary of a sweep folder or a run folder");
  cmd->add_option("DIR", args->dir, "Sweep folder (sweep.json) or run folder (metrics.json)")->required();
  cmd->add_option("--direction", args->direction, "Run folder: whose CAVs the space-time plot draws (ab|ba)")
      ->check(CLI::IsMember({"ab", "ba"}));
  cmd->callback([args] { std::exit(RunReport(*args)); });
}

}  // namespace overtake::cli
