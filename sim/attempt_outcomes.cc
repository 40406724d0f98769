#include "sim/attempt_outcomes.h"

#include "formulation/time_grid.h"

namespace overtake::sim {

AttemptOutcomes SummarizeAttempts(const std::vector<Attempt>& attempts, double measured_from, double short_abort_s) {
  AttemptOutcomes o;
  for (const Attempt& a : attempts) {
    if (!formulation::AtOrBefore(measured_from, a.start) || a.outcome == "open") continue;
    ++o.attempts;
    if (a.outcome == "success") {
      ++o.passed;
      o.passed_by_fallback += a.ended_by == "fallback";
    } else if (a.outcome == "failed") {
      if (a.ended_by == "plan")
        ++o.aborted_by_plan;
      else if (a.ended_by == "fallback")
        ++o.returned_by_fallback;
      else
        ++o.returned_by_sumo;
      if (a.passed == 0 && a.end - a.start <= short_abort_s + 1e-6) ++o.short_aborts;
    } else if (a.outcome == "left") {
      ++o.left_road;
    } else {
      ++o.unfinished;
    }
  }
  return o;
}

nlohmann::json AttemptOutcomesJson(const AttemptOutcomes& o) {
  nlohmann::json j;
  j["short_aborts"] = o.short_aborts;
  j["short_abort_ratio"] = o.attempts > 0 ? static_cast<double>(o.short_aborts) / o.attempts : 0.0;
  j["attempts_by_end"] = {{"passed", o.passed},
                          {"passed_by_fallback", o.passed_by_fallback},
                          {"aborted_by_plan", o.aborted_by_plan},
                          {"returned_by_fallback", o.returned_by_fallback},
                          {"returned_by_sumo", o.returned_by_sumo},
                          {"left_road", o.left_road},
                          {"unfinished", o.unfinished}};
  return j;
}

}  // namespace overtake::sim
