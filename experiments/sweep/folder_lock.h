// One sweep at a time per sweep folder: an exclusive flock(2) on DIR/.sweep.lock, held for the
// life of the process that took it (`overtake sweep`, `overtake report`). The kernel drops it
// when that process ends, however it ends (kill -9 included), so no stale lock ever blocks the
// next sweep; the file stays and holds the last holder's pid, for the message. The descriptor is
// close-on-exec: the runs a sweep starts do not hold its lock.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace overtake::experiments {

class FolderLock {
 public:
  // Takes the lock of `dir` (which must exist) without waiting: nullopt when another process
  // holds it, with `why` saying so (with its pid when known); throws std::runtime_error naming
  // the lock file when it cannot be opened.
  static std::optional<FolderLock> TryTake(const std::filesystem::path& dir, std::string* why);
  // The same for a reader of the folder (`overtake report`), which writes nothing it does not
  // own: the lock file is neither created nor written; without one (no sweep ever ran there
  // under a lock) the result holds nothing.
  static std::optional<FolderLock> TryTakeToRead(const std::filesystem::path& dir, std::string* why);

  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

  static constexpr const char* kFileName = ".sweep.lock";

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  // Locks the open `fd` of `dir`'s lock file, or closes it and says who holds it.
  static std::optional<FolderLock> Lock(int fd, const std::filesystem::path& dir, std::string* why);
  int fd_ = -1;
};

}  // namespace overtake::experiments
