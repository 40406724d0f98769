#include "experiments/sweep/joblog.h"

#include <fstream>
#include <sstream>

namespace overtake::experiments {

std::optional<JoblogEntry> ParseJoblogLine(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  std::string field;
  while (fields.size() < 8 && std::getline(in, field, '\t')) fields.push_back(field);
  if (fields.size() < 8) return std::nullopt;
  try {
    std::size_t used = 0;
    JoblogEntry e;
    const unsigned long seq = std::stoul(fields[0], &used);
    if (used != fields[0].size() || seq == 0) return std::nullopt;  // the header: "Seq"
    e.seq = seq;
    e.host = fields[1];
    e.runtime_s = std::stod(fields[3]);
    const int exitval = std::stoi(fields[6]);
    const int signal = std::stoi(fields[7]);
    e.exit_code = signal != 0 ? -signal : exitval;
    return e;
  } catch (const std::exception&) {  // std::invalid_argument, std::out_of_range
    return std::nullopt;
  }
}

std::vector<JoblogEntry> JoblogReader::ReadNew() {
  std::vector<JoblogEntry> entries;
  std::ifstream in(path_, std::ios::binary);
  if (!in) return entries;
  in.seekg(static_cast<std::streamoff>(offset_));
  std::string line;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no newline yet: parallel is still writing this line
    offset_ += line.size() + 1;
    if (auto e = ParseJoblogLine(line)) entries.push_back(*e);
  }
  return entries;
}

}  // namespace overtake::experiments
