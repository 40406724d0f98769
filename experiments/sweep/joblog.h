// GNU parallel's --joblog: one tab-separated line per finished job,
//   Seq  Host  Starttime  JobRuntime  Send  Receive  Exitval  Signal  Command
// after a header line. Seq is the job's line number in the job list (from 1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace overtake::experiments {

struct JoblogEntry {
  std::size_t seq = 0;     // 1-based line of the job list
  std::string host;        // ":" for this machine
  double runtime_s = 0.0;  // JobRuntime
  int exit_code = 0;       // Exitval, or -Signal when the job was killed by a signal
};

// One line; nullopt for the header and for a line that is not a complete entry.
std::optional<JoblogEntry> ParseJoblogLine(const std::string& line);

// Reads the entries appended to a joblog since `offset` (bytes), a complete line at a time,
// so that it can be polled while GNU parallel writes it.
class JoblogReader {
 public:
  JoblogReader(std::filesystem::path path, std::uintmax_t offset) : path_(std::move(path)), offset_(offset) {}
  std::vector<JoblogEntry> ReadNew();

 private:
  std::filesystem::path path_;
  std::uintmax_t offset_;
};

}  // namespace overtake::experiments
