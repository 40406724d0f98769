// The claims section of report.md: the paper's claims, each checked on the sweep's data and
// marked "holds" or "does not hold" with the numbers behind it.
#pragma once

#include <string>

#include "experiments/report/seed_aggregation.h"

namespace overtake::experiments {

// Markdown ("## Claims checked on the data" and one bullet per claim), for a grid over
// cav.mode (with single, cooperative, global) and traffic.flow or traffic.penetration, any
// other axis with one value:
//  - at every x, cooperative lies between single and global, in success ratio and in
//    attempts per CAV;
//  - the gain of cooperative over single, mean over x: in successful overtakes per CAV
//    (coop / single - 1) and in fewer failed attempts per CAV (1 - coop / single), against
//    the paper's "around 40 %";
//  - zero collisions involving a CAV, over every run of the MPC modes;
//  - solve times: the largest p99 against the control period, the mean against the paper's
//    32.36 ms.
// The claims that need modes a grid lacks are listed as not checked, with the reason.
std::string ClaimsMarkdown(const SeedAggregate& aggregate, double control_period_ms);

}  // namespace overtake::experiments
