// The run folder of a sweep point, DIR/runs/<id>/, and the record of the overrides it was
// (or will be) run with, `point.json`, which makes a resumed sweep safe: existing results
// are reused only when they came from the same base config and overrides.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/sweep/grid.h"
#include "experiments/sweep/point_status.h"

namespace overtake::experiments {

struct PointCommand {
  std::filesystem::path folder;   // DIR/runs/<id>, absolute
  std::filesystem::path base;     // the base run config
  std::vector<std::string> sets;  // the --set overrides: fixed ones, then the grid values

  // binary simulate --quiet --config BASE --out FOLDER --set S1 --set S2 ...
  std::vector<std::string> Argv(const std::filesystem::path& binary) const;
};

PointCommand MakePointCommand(const std::filesystem::path& sweep_dir, const SweepSpec& spec,
                              const SweepPoint& point);

// kSkipped when metrics.json exists from the same command (or with no point.json, from a
// run made by hand), kStale when from another command, kPending when there is no result.
PointStatus ExistingResult(const PointCommand& command);

// Creates the folder and writes point.json (atomically).
void PreparePointFolder(const PointCommand& command);

// What a finished run of `command` gave, whichever executor ran it: kRan needs exit code 0
// and a metrics.json; otherwise kFailed with the exit code (or -signal) and its log.
PointResult RunOutcome(const PointCommand& command, int exit_code, double wall_s);

}  // namespace overtake::experiments
