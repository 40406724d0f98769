#include "experiments/sweep/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace overtake::experiments {
namespace {

// The pid the lock file holds, "" when it holds none.
std::string HolderPid(int fd) {
  char buffer[32] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  std::string pid(buffer, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid;
}

}  // namespace

std::optional<FolderLock> FolderLock::Lock(int fd, const std::filesystem::path& dir, std::string* why) {
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return FolderLock(fd);
  const int error = errno;
  const std::string pid = HolderPid(fd);
  ::close(fd);
  if (error != EWOULDBLOCK)
    throw std::runtime_error((dir / kFileName).string() + ": cannot lock: " + std::strerror(error));
  if (why)
    *why = dir.string() + " is in use by another sweep or report" + (pid.empty() ? "" : " (pid " + pid + ")") +
           "; wait for it to end, or use another folder";
  return std::nullopt;
}

std::optional<FolderLock> FolderLock::TryTake(const std::filesystem::path& dir, std::string* why) {
  const std::filesystem::path file = dir / kFileName;
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(file.string() + ": cannot open the sweep lock: " + std::strerror(errno));
  std::optional<FolderLock> lock = Lock(fd, dir, why);
  if (!lock) return lock;
  // The holder's pid, for the message of the next one (the lock holds without it).
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) == 0) (void)!::pwrite(fd, pid.data(), pid.size(), 0);
  return lock;
}

std::optional<FolderLock> FolderLock::TryTakeToRead(const std::filesystem::path& dir, std::string* why) {
  const std::filesystem::path file = dir / kFileName;
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) return FolderLock(-1);
    throw std::runtime_error(file.string() + ": cannot open the sweep lock: " + std::strerror(errno));
  }
  return Lock(fd, dir, why);
}

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor drops the flock
}

}  // namespace overtake::experiments
