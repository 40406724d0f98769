// The sumo-gui process of `overtake simulate --gui`: started by this program (not through a
// shell), its output into a log file, ended when the run ends. SUMO-free.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace overtake::sim {

// A TCP port on localhost that was free a moment ago (bound to port 0, then released).
int FreeLocalPort();

class ChildProcess {
 public:
  // Starts argv[0] (searched on PATH) with stdin from /dev/null and stdout and stderr appended
  // to `log`. Throws std::runtime_error when it cannot be started.
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log);
  // Waits for the process up to 10 s, then ends it (SIGTERM, SIGKILL).
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // True while the process runs; once it exited, its exit status in `status` (if given):
  // the exit code, or 128 + the signal that ended it.
  bool Running(int* status = nullptr);
  // Waits up to `timeout_s` for the process to exit; true when it did.
  bool Wait(double timeout_s);

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

}  // namespace overtake::sim
