#include "io/csv.h"

#include <cmath>
#include <cstdio>

#include "io/number_text.h"

namespace overtake::io {

std::string CsvCell(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string CsvLine(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ',';
    line += CsvCell(cells[i]);
  }
  return line + "\n";
}

std::string CsvNumber(double x) { return std::isfinite(x) ? NumberText(x) : std::string(); }

std::string CsvRounded(double x, int significant_digits) {
  if (!std::isfinite(x)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant_digits, x);
  return buf;
}

CsvFile::CsvFile(std::filesystem::path path, const std::vector<std::string>& header) : file_(std::move(path)) {
  Row(header);
}

void CsvFile::Row(const std::vector<std::string>& cells) { file_.stream() << CsvLine(cells); }

void WriteCsvFile(const std::filesystem::path& path, const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows) {
  CsvFile file(path, header);
  for (const std::vector<std::string>& row : rows) file.Row(row);
  file.Commit();
}

}  // namespace overtake::io
