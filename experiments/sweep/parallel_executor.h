// `--executor parallel`: the points still to run as a job list, one shell command line per
// point (shell_line.h: the local executor's command), run by GNU parallel, which can
// spread the jobs over machines (--sshlogin / --sshloginfile; every machine must see the
// binary, the base config and the sweep folder at the same paths: a shared filesystem).
// Files in DIR/parallel/:
//   jobs         the job list (line k = the k-th point still to run, in point order)
//   joblog       GNU parallel's --joblog (host, runtime, exit code per job)
//   joblog.N     an earlier joblog, moved aside when the job list changed
//   parallel.log GNU parallel's own stdout and stderr
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/sweep/point_folder.h"
#include "experiments/sweep/point_status.h"

namespace overtake::experiments {

struct ParallelSettings {
  std::filesystem::path program;       // GNU parallel (FindProgram("parallel"))
  std::filesystem::path binary;        // the overtake binary the jobs run
  std::filesystem::path dir;           // DIR/parallel
  int jobs = 1;                        // -j: jobs at a time on each machine
  std::vector<std::string> sshlogins;  // --sshlogin, each as GNU parallel takes it ("4/user@host", ":")
  std::string sshloginfile;            // --sshloginfile, "" for none
};

// The job list: PointShellLine of commands[i] for i in `todo`, one per line.
std::string JobList(const std::vector<PointCommand>& commands, const std::vector<std::size_t>& todo,
                    const std::filesystem::path& binary);

// parallel --joblog DIR/joblog --resume-failed -j N [--sshlogin L ...] [--sshloginfile F] -a DIR/jobs
std::vector<std::string> ParallelArgv(const ParallelSettings& settings);

// Writes the job list, runs GNU parallel on it and reports each point as its joblog line
// appears. Returns a result per command (kPending for those not in `todo`); a point GNU
// parallel did not run is kFailed, pointing at parallel.log.
std::vector<PointResult> RunWithParallel(const std::vector<PointCommand>& commands,
                                         const std::vector<std::size_t>& todo, const ParallelSettings& settings,
                                         const PointFinished& on_finished);

}  // namespace overtake::experiments
