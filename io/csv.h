// CSV text (RFC 4180) and CSV files written atomically. Every CSV file of the toolkit goes
// through here: events.csv, solves.csv, trajectories.csv of a run; summary.csv and
// aggregate.csv of a sweep report.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.h"

namespace overtake::io {

// A cell: the text as is, or in double quotes with each quote doubled when it holds a
// comma, a quote or a line break.
std::string CsvCell(std::string_view text);
// One line: the cells through CsvCell, separated by commas, ending in '\n'.
std::string CsvLine(const std::vector<std::string>& cells);

// A number cell that reads back as the same double (NumberText); empty for inf and NaN.
std::string CsvNumber(double x);
// A number cell for tables people read: `significant_digits` digits as printf's %.<n>g,
// e.g. 0.333333 for 1/3 with 6; empty for inf and NaN.
std::string CsvRounded(double x, int significant_digits);

// A CSV file streamed to a temporary file (AtomicFile) and renamed onto `path` by Commit();
// nothing is left behind when destroyed uncommitted.
class CsvFile {
 public:
  CsvFile(std::filesystem::path path, const std::vector<std::string>& header);
  void Row(const std::vector<std::string>& cells);  // each cell through CsvCell
  void Commit() { file_.Commit(); }

 private:
  AtomicFile file_;
};

// Writes a whole CSV file atomically: the header line, then one line per row.
void WriteCsvFile(const std::filesystem::path& path, const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows);

}  // namespace overtake::io
