// Helpers for the tests that kill a sweep or one of its runs: start `overtake sweep` in the
// background, find the processes of a sweep by an argument they carry (a point folder, the
// job log), wait for files and processes, and look for AtomicFile temporaries left behind.
#pragma once

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "experiments/sweep/process.h"
#include "io/output_folder.h"

namespace overtake::test_support {

// `overtake sweep ARGS...` started in the background, its stderr in `err`; returns its pid.
inline pid_t StartSweep(const std::vector<std::string>& args, const std::filesystem::path& err) {
  std::vector<std::string> argv = {OVERTAKE_BINARY, "sweep"};
  argv.insert(argv.end(), args.begin(), args.end());
  experiments::Redirects redirects;
  redirects.err = err;
  return experiments::StartProcess(argv, redirects);
}

// The exit code of a child started here (-signal when killed by a signal).
inline int WaitForExit(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1000;
  }
  return experiments::ExitCodeOf(status);
}

// The live (not zombie) processes with an argument that contains `needle`.
inline std::vector<pid_t> ProcessesWithArgument(const std::string& needle) {
  std::vector<pid_t> pids;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const std::size_t paren = line.rfind(')');
    if (paren == std::string::npos || paren + 2 >= line.size() || line[paren + 2] == 'Z') continue;
    std::ifstream cmdline(e.path() / "cmdline");
    std::string arg;
    while (std::getline(cmdline, arg, '\0')) {
      if (arg.find(needle) != std::string::npos) {
        pids.push_back(static_cast<pid_t>(std::stol(name)));
        break;
      }
    }
  }
  return pids;
}

// Polls `done` every 10 ms; false when it is still false after `timeout_s`.
inline bool WaitUntil(const std::function<bool()>& done, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// The pid of a process writing an AtomicFile temporary directly in `dir` (its name ends in
// the writer's pid), 0 when there is none: a cheap way to catch a run in the middle.
inline pid_t WriterOfATemporary(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (io::IsTemporaryName(name)) return static_cast<pid_t>(std::stol(name.substr(name.rfind('.') + 1)));
  }
  return 0;
}

// The AtomicFile temporaries (`*.tmp.<pid>`) anywhere under `dir`.
inline std::vector<std::filesystem::path> Temporaries(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> found;
  if (!std::filesystem::exists(dir)) return found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (io::IsTemporaryName(e.path().filename().string())) found.push_back(e.path());
  }
  return found;
}

}  // namespace overtake::test_support
