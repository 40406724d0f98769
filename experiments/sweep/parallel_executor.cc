#include "experiments/sweep/parallel_executor.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "experiments/sweep/joblog.h"
#include "experiments/sweep/process.h"
#include "experiments/sweep/shell_line.h"
#include "io/atomic_file.h"

namespace overtake::experiments {
namespace {

namespace fs = std::filesystem;

// The whole file, "" when there is none.
std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// GNU parallel maps joblog lines to jobs by Seq alone, so a joblog is only valid for the
// job list it was written for. It is kept (and --resume-failed skips what it lists as
// succeeded) only when the list is unchanged; otherwise it is moved to joblog.N.
void SetAsideStaleJoblog(const fs::path& dir, const std::string& job_list) {
  const fs::path joblog = dir / "joblog";
  if (!fs::exists(joblog) || ReadText(dir / "jobs") == job_list) return;
  int n = 1;
  while (fs::exists(dir / ("joblog." + std::to_string(n)))) ++n;
  fs::rename(joblog, dir / ("joblog." + std::to_string(n)));
}

}  // namespace

std::string JobList(const std::vector<PointCommand>& commands, const std::vector<std::size_t>& todo,
                    const fs::path& binary) {
  std::string text;
  for (std::size_t i : todo) text += PointShellLine(commands[i], binary) + "\n";
  return text;
}

std::vector<std::string> ParallelArgv(const ParallelSettings& s) {
  // --resume-failed rather than --resume: a job that failed before is run again, as the
  // local executor reruns a failed point.
  std::vector<std::string> argv = {s.program.string(), "--joblog", (s.dir / "joblog").string(), "--resume-failed",
                                   "-j", std::to_string(s.jobs < 1 ? 1 : s.jobs)};
  for (const std::string& login : s.sshlogins) {
    argv.push_back("--sshlogin");
    argv.push_back(login);
  }
  if (!s.sshloginfile.empty()) {
    argv.push_back("--sshloginfile");
    argv.push_back(s.sshloginfile);
  }
  argv.push_back("-a");
  argv.push_back((s.dir / "jobs").string());
  return argv;
}

std::vector<PointResult> RunWithParallel(const std::vector<PointCommand>& commands,
                                         const std::vector<std::size_t>& todo, const ParallelSettings& settings,
                                         const PointFinished& on_finished) {
  std::vector<PointResult> results(commands.size());
  std::vector<bool> reported(commands.size(), false);
  const auto report = [&](std::size_t i, const PointResult& r) {
    results[i] = r;
    reported[i] = true;
    if (on_finished) on_finished(i, r);
  };
  if (todo.empty()) return results;  // nothing to run: leave the job list and joblog as they are
  fs::create_directories(settings.dir);
  const std::string job_list = JobList(commands, todo, settings.binary);
  SetAsideStaleJoblog(settings.dir, job_list);
  io::AtomicWriteFile(settings.dir / "jobs", job_list);
  const fs::path joblog = settings.dir / "joblog";
  JoblogReader reader(joblog, fs::exists(joblog) ? fs::file_size(joblog) : 0);

  Redirects redirects;
  redirects.out = settings.dir / "parallel.log";
  redirects.err = redirects.out;
  // The job lines are POSIX shell; without this GNU parallel would use the user's $SHELL.
  // GNU parallel dies with the sweep, and its jobs with it (kExitWithParentEnv).
  const pid_t pid = StartProcess(KilledWithThisProcess(ParallelArgv(settings)), redirects,
                                 {"PARALLEL_SHELL=/bin/sh", kExitWithParentEnv});
  int parallel_exit = 127;
  if (pid > 0) {
    bool running = true;
    while (running) {
      int status = 0;
      const pid_t done = ::waitpid(pid, &status, WNOHANG);
      if (done == pid || (done < 0 && errno != EINTR)) {
        running = false;
        parallel_exit = done == pid ? ExitCodeOf(status) : 127;
      }
      // Joblog lines written before parallel exited are read in this same pass.
      for (const JoblogEntry& e : reader.ReadNew()) {
        if (e.seq < 1 || e.seq > todo.size()) continue;
        const std::size_t i = todo[e.seq - 1];
        report(i, RunOutcome(commands[i], e.exit_code, e.runtime_s));
      }
      if (running) std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
  }
  for (std::size_t i : todo) {
    if (reported[i]) continue;
    PointResult r;
    r.status = PointStatus::kFailed;
    r.exit_code = 127;
    r.message = pid < 0 ? "cannot start " + settings.program.string() + ": " + std::strerror(-pid)
                        : "not run by GNU parallel (exit code " + std::to_string(parallel_exit) + "), see " +
                              redirects.out.string();
    report(i, r);
  }
  return results;
}

}  // namespace overtake::experiments
