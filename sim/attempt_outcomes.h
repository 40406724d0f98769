// How the overtaking attempts of a run ended, and the short aborts among them.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "sim/events.h"

namespace overtake::sim {

struct AttemptOutcomes {
  int attempts = 0;
  int passed = 0;                // success: ahead of a vehicle it was behind when it left
  int passed_by_fallback = 0;    // of those, returned by a fallback's command (a cut-in risk)
  int aborted_by_plan = 0;       // returned having passed nobody, by the plan's command
  int returned_by_fallback = 0;  // returned having passed nobody, by a fallback's command
  int returned_by_sumo = 0;      // returned having passed nobody with no command (SUMO; baselines)
  int left_road = 0;             // reached the road end (or was removed) in the oncoming lane
  int unfinished = 0;            // still in the oncoming lane when the run ended
  int short_aborts = 0;          // returned within short_abort_s having passed nobody
};

// Over the closed attempts that started at or after `measured_from` (the warm-up, s). A short
// abort is an attempt that returned (outcome "failed", whoever commanded it) having passed
// nobody, with end - start <= short_abort_s (+1e-6 s for the 0.1 s step arithmetic).
AttemptOutcomes SummarizeAttempts(const std::vector<Attempt>& attempts, double measured_from,
                                  double short_abort_s = 2.0);

// metrics.json: short_aborts, short_abort_ratio (of attempts, 0 without attempts) and
// attempts_by_end {passed, passed_by_fallback, aborted_by_plan, returned_by_fallback,
// returned_by_sumo, left_road, unfinished}.
nlohmann::json AttemptOutcomesJson(const AttemptOutcomes& outcomes);

}  // namespace overtake::sim
