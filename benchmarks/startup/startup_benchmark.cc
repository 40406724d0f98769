// Wall time of whole `overtake` processes, from fork to exit: what a script that calls the
// command once per instance pays. `overtake` links no SUMO (overtake-simulate does), so
// `backends`, `--version` and a one-instance `solve` load only the solver libraries.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <vector>

extern char** environ;

namespace {

// Runs OVERTAKE_BINARY with `args`, stdout and stderr to /dev/null; the exit status.
int Run(const std::vector<std::string>& args) {
  std::vector<std::string> words = {OVERTAKE_BINARY};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&io, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &io, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&io);
  if (spawned != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void Command(benchmark::State& state, const std::vector<std::string>& args) {
  for (auto _ : state) {
    if (Run(args) != 0) {
      state.SkipWithError("the command failed");
      return;
    }
  }
}

const std::string kInstance = std::string(OVERTAKE_DATA_DIR) + "/instances/inst-000.json";

}  // namespace

BENCHMARK_CAPTURE(Command, version, std::vector<std::string>{"--version"})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Command, backends, std::vector<std::string>{"backends"})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Command, solve_one_instance, std::vector<std::string>{"solve", kInstance})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// For contrast: the one command that loads SUMO (overtake-simulate's ~230 shared libraries).
BENCHMARK_CAPTURE(Command, simulate_help, std::vector<std::string>{"simulate", "--help"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
