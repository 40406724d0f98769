// report.md of a sweep: what was run, one table row per grid point (seeds aggregated),
// the figures, and what is missing.
#pragma once

#include <string>
#include <vector>

#include "experiments/report/seed_aggregation.h"
#include "experiments/report/sweep_figures.h"
#include "experiments/sweep/sweep_manifest.h"

namespace overtake::experiments {

std::string SweepReportMarkdown(const SweepManifest& manifest, const SeedAggregate& aggregate,
                                const std::vector<Figure>& figures, const std::vector<std::string>& problems);

}  // namespace overtake::experiments
