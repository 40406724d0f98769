// Result files written whole or not at all: the text goes to a temporary file in the same
// folder, `<path>.tmp.<pid>`, which is renamed onto `path` only when complete (a rename
// within one file system replaces the old file at once). A failing writer, or one that
// stops early, leaves the earlier file as it was.
#pragma once

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

namespace overtake::io {

// "<path>.tmp.<pid>", beside `path`.
std::filesystem::path TempPathFor(const std::filesystem::path& path);

// A file being written: a stream to TempPathFor(path), renamed onto `path` by Commit();
// the temporary file is removed when it is destroyed uncommitted.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);  // throws std::runtime_error naming the file
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, closes and renames; throws std::runtime_error naming the file on failure
  // (the temporary file is removed).
  void Commit();

 private:
  std::filesystem::path path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `text` to `path` atomically (AtomicFile).
void AtomicWriteFile(const std::filesystem::path& path, const std::string& text);

}  // namespace overtake::io
