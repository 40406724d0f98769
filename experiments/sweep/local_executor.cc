#include "experiments/sweep/local_executor.h"

#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>

#include "experiments/sweep/process.h"

namespace overtake::experiments {
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  std::size_t index;
  Clock::time_point start;
};

}  // namespace

std::vector<PointResult> RunLocally(const std::vector<PointCommand>& commands, const std::vector<std::size_t>& todo,
                                    const LocalExecutorSettings& settings, const PointFinished& on_finished) {
  std::vector<PointResult> results(commands.size());
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  const std::size_t jobs = settings.jobs < 1 ? 1 : static_cast<std::size_t>(settings.jobs);
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && running.size() < jobs) {
      const std::size_t i = todo[next++];
      Redirects redirects;
      redirects.err = commands[i].folder / "simulate.log";
      const pid_t pid = StartProcess(commands[i].Argv(settings.binary), redirects, {kExitWithParentEnv});
      if (pid < 0) {
        results[i].status = PointStatus::kFailed;
        results[i].exit_code = 127;
        results[i].message = "cannot start " + settings.binary.string() + ": " + std::strerror(-pid);
        if (on_finished) on_finished(i, results[i]);
        continue;
      }
      running[pid] = {i, Clock::now()};
    }
    if (running.empty()) continue;
    int wait_status = 0;
    const pid_t pid = ::waitpid(-1, &wait_status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;  // no children left (ECHILD): nothing more will finish
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // a child this executor did not start
    const std::size_t i = it->second.index;
    const double wall_s = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    running.erase(it);
    results[i] = RunOutcome(commands[i], ExitCodeOf(wait_status), wall_s);
    if (on_finished) on_finished(i, results[i]);
  }
  return results;
}

}  // namespace overtake::experiments
