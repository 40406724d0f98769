// `--executor slurm`: an sbatch array script with one task per sweep point still to run,
// and its submission. After the array has finished, the same `overtake sweep` command finds
// every result, skips all points and writes sweep.json and summary.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/sweep/point_folder.h"

namespace overtake::experiments {

struct SlurmOptions {
  std::string time;     // --time per task, Slurm's form ("30", "1:00:00", "1-12:00:00"); "" = the partition's default
  std::string mem;      // --mem per task, Slurm's form ("2G", "500M", "4000"); "" = the cluster's default
  int max_running = 0;  // at most this many tasks at a time (--array=0-N%max_running); 0 = no limit
};

// Slurm's time forms: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S (digits only).
bool IsSlurmTime(const std::string& text);
// Slurm's memory form: digits with an optional unit K, M, G or T (no unit: megabytes).
bool IsSlurmMemory(const std::string& text);

// Task k of the array (SLURM_ARRAY_TASK_ID = k) runs commands[todo[k]] (PointShellLine);
// its Slurm output goes to DIR/slurm/task-<k>.log. `todo` must not be empty.
std::string SlurmArrayScript(const std::vector<PointCommand>& commands, const std::vector<std::size_t>& todo,
                             const std::filesystem::path& binary, const std::filesystem::path& sweep_dir,
                             const SlurmOptions& options);

// Runs `sbatch --parsable SCRIPT` and returns the job id; throws SweepError with sbatch's
// message (its stderr, kept in `err`) when it fails.
std::string SubmitSlurmScript(const std::filesystem::path& sbatch, const std::filesystem::path& script,
                              const std::filesystem::path& err);

}  // namespace overtake::experiments
