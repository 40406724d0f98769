// The points of a sweep: the Cartesian product of the grid axes, each with a stable id
// built from its values (the run folder name), e.g. "flow=4_mode=single_seed=1" (no commas:
// SUMO tools read a comma in a path as a list separator).
#pragma once

#include <string>
#include <vector>

#include "experiments/sweep/sweep_spec.h"

namespace overtake::experiments {

struct SweepPoint {
  std::string id;                  // folder name under DIR/runs/
  std::vector<Assignment> values;  // one per grid axis, in axis order
};

// All points, the first axis varying slowest (nested loops in file order):
// |points| = Π_k |values_k|, and no grid at all gives one point with id "base".
std::vector<SweepPoint> ExpandGrid(const std::vector<GridAxis>& grid);

// The short name of each axis in ids and tables: the key's last segment ("traffic.flow" ->
// "flow") unless two axes share it, then the whole key.
std::vector<std::string> AxisLabels(const std::vector<GridAxis>& grid);

// A value as it appears in an id: strings unquoted, characters other than
// [A-Za-z0-9._+-] replaced by '_'.
std::string IdValue(const std::string& toml_value);

// The `--set` arguments of a point: the fixed overrides, then the point's grid values.
std::vector<std::string> PointOverrides(const SweepSpec& spec, const SweepPoint& point);

}  // namespace overtake::experiments
