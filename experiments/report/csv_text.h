// Cells of the report's CSV files.
#pragma once

#include <string>
#include <vector>

namespace overtake::experiments {

// A number as a CSV cell: %.6g, empty for NaN.
std::string CsvNumber(double x);
// A cell quoted when it holds a comma or a quote (RFC 4180).
std::string CsvCell(const std::string& text);
std::string CsvLine(const std::vector<std::string>& cells);

}  // namespace overtake::experiments
