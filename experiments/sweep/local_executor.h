// Runs sweep points as `overtake simulate` processes on this machine, at most `jobs` at a
// time (libsumo is one simulation per process). Each process writes its stderr to
// <folder>/simulate.log; its stdout (the metrics.json text) is discarded.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/sweep/point_folder.h"
#include "experiments/sweep/point_status.h"

namespace overtake::experiments {

struct LocalExecutorSettings {
  std::filesystem::path binary;  // the overtake binary (the running one: /proc/self/exe)
  int jobs = 1;                  // processes at a time, >= 1
};

// Runs commands[i] for every i in `todo`; returns a result per command (kPending for those
// not in `todo`). kRan needs exit code 0 and a metrics.json.
std::vector<PointResult> RunLocally(const std::vector<PointCommand>& commands, const std::vector<std::size_t>& todo,
                                    const LocalExecutorSettings& settings, const PointFinished& on_finished);

}  // namespace overtake::experiments
