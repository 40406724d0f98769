#include "io/atomic_file.h"

#include <unistd.h>

#include <stdexcept>
#include <system_error>

namespace overtake::io {

std::filesystem::path TempPathFor(const std::filesystem::path& path) {
  return path.parent_path() / (path.filename().string() + ".tmp." + std::to_string(::getpid()));
}

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), tmp_(TempPathFor(path_)), out_(tmp_, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error("cannot write " + tmp_.string());
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicFile::Commit() {
  out_.flush();
  if (!out_) throw std::runtime_error("write failed: " + tmp_.string());
  out_.close();
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw std::runtime_error("cannot rename into " + path_.string() + ": " + ec.message());
  committed_ = true;
}

void AtomicWriteFile(const std::filesystem::path& path, const std::string& text) {
  AtomicFile file(path);
  file.stream() << text;
  file.Commit();
}

}  // namespace overtake::io
