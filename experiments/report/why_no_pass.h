// The report's "Why no pass" section: at the decisions of CAVs behind a slower same-direction
// leader in their own lane, what happened to the pass (solves.csv `pass`, metrics.json
// `pass_outcomes`) and the sight distance they had, per group of the sweep.
#pragma once

#include <string>

#include "experiments/report/seed_aggregation.h"

namespace overtake::experiments {

// A markdown section with one row per group: decisions per run, the shares of them (pooled over
// the seeds) that yielded, were infeasible, left unsolved, not chosen and applied, and the
// sight's median (mean over seeds of each run's p10, p50, p90). Empty when no group has such
// decisions (the paper's profile and the baselines have none).
std::string WhyNoPassMarkdown(const SeedAggregate& aggregate);

}  // namespace overtake::experiments
