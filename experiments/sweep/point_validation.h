// Checks every point's run config in process before any run starts, with the readers that
// `overtake simulate` uses: an unknown key or a bad value fails the sweep at once, by name.
#pragma once

#include <vector>

#include "experiments/sweep/grid.h"
#include "experiments/sweep/sweep_spec.h"

namespace overtake::experiments {

// Throws SweepError "<sweep file>: point <id>: <the config error, naming the key>", or
// for two points with the same id (values that differ only in characters ids replace).
void ValidatePoints(const SweepSpec& spec, const std::vector<SweepPoint>& points);

}  // namespace overtake::experiments
