// `overtake report DIR` for a sweep folder (has sweep.json): summary.csv (per point),
// report/aggregate.csv (over seeds), the figures and report/report.md.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace overtake::experiments {

struct SweepReportSummary {
  std::filesystem::path report_md;     // DIR/report/report.md
  std::vector<std::string> figures;    // PNG paths
  std::vector<std::string> problems;   // missing points, figures gnuplot could not draw
  int points = 0;                      // in the grid
  int rows = 0;                        // with results
};

// Writes DIR/summary.csv only (what `overtake sweep` does after its runs); returns rows.
int WriteSweepSummary(const std::filesystem::path& sweep_dir);

// The whole report. DIR/report/ must be missing, empty or an earlier report's (its files are
// replaced): a file no report writes there is io::OutputFolderError before anything is written.
SweepReportSummary WriteSweepReport(const std::filesystem::path& sweep_dir);

}  // namespace overtake::experiments
