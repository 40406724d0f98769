// Child processes without a shell in between: the sweep's `overtake simulate` runs and the
// programs the executors hand them to (GNU parallel, sbatch). posix_spawn, so that a large
// parent (libsumo is linked in) is not copied for each child.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace overtake::experiments {

// Where the child's standard streams go; stdin and stdout default to /dev/null. An empty
// `err` leaves stderr shared with the parent.
struct Redirects {
  std::filesystem::path in = "/dev/null";
  std::filesystem::path out = "/dev/null";  // truncated
  std::filesystem::path err;                // truncated
};

// In the environment of every run a sweep starts (and of GNU parallel, which passes it on):
// the run dies with its parent (cli/exit_with_parent.h), so that a killed sweep leaves no
// run going.
inline constexpr const char* kExitWithParentEnv = "OVERTAKE_EXIT_WITH_PARENT=1";

// argv run under `setpriv --pdeathsig KILL` (util-linux), which kills it when this process
// dies: for a program that cannot ask for it itself (GNU parallel). argv as it is when
// setpriv is not installed.
std::vector<std::string> KilledWithThisProcess(std::vector<std::string> argv);

// Starts argv[0] (a path; see FindProgram) with the parent's environment plus `extra_env`
// ("NAME=value" entries, which win over the parent's). Returns the pid, or -errno.
pid_t StartProcess(const std::vector<std::string>& argv, const Redirects& redirects,
                   const std::vector<std::string>& extra_env = {});

// The program's path as execvp finds it (a name with a '/' is taken as it is), or nullopt
// when no executable of that name is on PATH.
std::optional<std::filesystem::path> FindProgram(const std::string& name);

// The exit code of a waitpid status, or -signal for a child killed by a signal.
int ExitCodeOf(int wait_status);

struct CapturedRun {
  int exit_code = 127;  // 127: could not be started
  std::string out;      // all of its stdout
};

// Runs argv to its end and returns its stdout; stderr goes to `err` (truncated).
CapturedRun RunCaptured(const std::vector<std::string>& argv, const std::filesystem::path& err);

}  // namespace overtake::experiments
