// `--executor slurm`: an sbatch array script with one task per sweep point still to run.
// Submit it with `sbatch DIR/slurm/sweep.sbatch`; afterwards the same `overtake sweep`
// command finds every result, skips all points and writes sweep.json and summary.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/sweep/point_folder.h"

namespace overtake::experiments {

// Task k of the array (SLURM_ARRAY_TASK_ID = k) runs commands[todo[k]].
std::string SlurmArrayScript(const std::vector<PointCommand>& commands, const std::vector<std::size_t>& todo,
                             const std::filesystem::path& binary, const std::filesystem::path& sweep_dir);

}  // namespace overtake::experiments
