// report.md of a sweep: what was run (paths relative to the repository that holds them), one
// table row per grid point (seeds aggregated), the claims checked on the data
// (report_claims.h), the figures, and what is missing.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/report/seed_aggregation.h"
#include "experiments/report/sweep_figures.h"
#include "experiments/sweep/sweep_manifest.h"

namespace overtake::experiments {

std::string SweepReportMarkdown(const SweepManifest& manifest, const SeedAggregate& aggregate,
                                const std::vector<Figure>& figures, const std::vector<std::string>& problems,
                                double control_period_ms, const std::string& solve_time_section = "");

// `path` relative to the git repository that holds it (the nearest parent folder with a
// .git), so that report.md reads the same on every clone; `path` itself outside any.
std::string RepoRelative(const std::filesystem::path& path);

}  // namespace overtake::experiments
