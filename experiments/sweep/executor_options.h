// The executor flags of `overtake sweep` and their checks. Everything here runs before the
// sweep writes anything, so that a rejected command leaves the output folder untouched.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/sweep/slurm_script.h"

namespace overtake::experiments {

enum class ExecutorKind {
  kLocal,     // runs the points here, --jobs at a time
  kParallel,  // a job list run by GNU parallel, here or over ssh
  kSlurm,     // an sbatch array script, submitted with --submit
};

struct ExecutorOptions {
  std::string executor = "local";      // --executor
  int jobs = 1;                        // --jobs (default: the number of cores)
  bool jobs_given = false;             // --jobs was on the command line (slurm: the %N throttle)
  std::vector<std::string> sshlogins;  // --sshlogin (parallel)
  std::string sshloginfile;            // --sshloginfile (parallel)
  std::string time;                    // --time (slurm)
  std::string mem;                     // --mem (slurm)
  bool submit = false;                 // --submit (slurm)
};

struct ResolvedExecutor {
  ExecutorKind kind = ExecutorKind::kLocal;
  std::filesystem::path program;  // GNU parallel, or sbatch with --submit; empty otherwise
  SlurmOptions slurm;             // kSlurm: the script's limits
};

// The executor named by --executor, with the program it needs found on PATH. Throws
// SweepError naming the flag and the expected form: an unknown executor, --jobs < 1, a flag
// of another executor (e.g. --submit with parallel), a malformed --time or --mem, GNU
// parallel or sbatch missing.
ResolvedExecutor ResolveExecutor(const ExecutorOptions& options);

}  // namespace overtake::experiments
