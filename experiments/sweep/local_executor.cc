#include "experiments/sweep/local_executor.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>

extern char** environ;

namespace overtake::experiments {
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
  std::size_t index;
  Clock::time_point start;
};

// posix_spawn of argv with stdout -> /dev/null, stderr -> log; returns the pid or -errno.
pid_t Spawn(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -rc;
}

PointResult Finished(const PointCommand& command, int wait_status, double wall_s) {
  PointResult r;
  r.wall_s = wall_s;
  r.exit_code = WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -WTERMSIG(wait_status);
  const std::string log = (command.folder / "simulate.log").string();
  if (r.exit_code == 0 && std::filesystem::exists(command.folder / "metrics.json")) {
    r.status = PointStatus::kRan;
    r.message = log;
  } else {
    r.status = PointStatus::kFailed;
    r.message = (r.exit_code < 0 ? "killed by signal " + std::to_string(-r.exit_code)
                                 : "exit code " + std::to_string(r.exit_code)) + ", see " + log;
  }
  return r;
}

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
      const pid_t pid = Spawn(commands[i].Argv(settings.binary), commands[i].folder / "simulate.log");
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
    results[i] = Finished(commands[i], wait_status, wall_s);
    if (on_finished) on_finished(i, results[i]);
  }
  return results;
}

}  // namespace overtake::experiments
