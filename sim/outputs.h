// Files of a run: every one is written to a temporary file in the same folder and renamed
// into place only when complete, so a failing run never leaves a half-written result.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace overtake::sim {

// Writes `text` to `path` atomically (temp file in the same folder, then rename).
void AtomicWriteFile(const std::filesystem::path& path, const std::string& text);

// A CSV file streamed to `<path>.tmp.<pid>` and renamed to `path` by Commit(); removed
// when destroyed uncommitted.
class CsvFile {
 public:
  CsvFile(std::filesystem::path path, const std::vector<std::string>& header);
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;

  void Row(const std::vector<std::string>& cells);
  void Commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Shortest text that reads back as the same double ("inf"/"nan" as empty cells).
std::string Num(double v);
// A CSV cell, quoted when it holds a comma, quote or newline.
std::string Cell(const std::string& text);

}  // namespace overtake::sim
