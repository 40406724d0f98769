#include <algorithm>

#include "solvers/rounding/pipeline_steps.h"

namespace overtake::rounding {

using formulation::kOwnLane;

void PolishRounding(const PipelineContext& context, const std::vector<int>& rounded, CandidatePool* pool) {
  const PipelineSettings& settings = context.settings;
  const bool rule = settings.consistent_sides;
  pool->Try(rounded, SidesFor(context, rounded, rule), {.step = CandidateStep::kRounding, .threshold = settings.threshold,
                                                        .consistent_sides = rule});
  if (settings.threshold_sweep != ThresholdSweep::kAlways) return;
  pool->Try(rounded, SidesFor(context, rounded, !rule),
            {.step = CandidateStep::kRounding, .threshold = settings.threshold, .consistent_sides = !rule,
             .other_side_rule = true});
  Sweep(context, rounded, CandidateStep::kSweep, pool);
}

void Sweep(const PipelineContext& context, const std::vector<int>& rounded, CandidateStep step, CandidatePool* pool) {
  const PipelineSettings& settings = context.settings;
  const std::vector<double>& x = context.relaxed.result.x;
  std::vector<double> thresholds;
  for (int j = 1; j <= context.instance.horizon; ++j) {
    const double d = x[context.encoding.LaneIndex(j)];
    if (d > settings.sweep_floor) thresholds.push_back(std::min(d, 1.0));
  }
  std::sort(thresholds.begin(), thresholds.end());
  thresholds.erase(std::unique(thresholds.begin(), thresholds.end()), thresholds.end());
  std::vector<std::vector<int>> tried{rounded};
  const bool rule = settings.consistent_sides;
  for (double theta : thresholds) {
    if (context.budget.Expired()) return;
    const std::vector<int> lane = RoundLanes(context, theta);
    if (std::find(tried.begin(), tried.end(), lane) != tried.end()) continue;
    tried.push_back(lane);
    pool->Try(lane, SidesFor(context, lane, rule), {.step = step, .threshold = theta, .consistent_sides = rule});
    // Always-on sweep: both side rules (each wins on some instances; a polish costs ~0.1 ms).
    if (settings.threshold_sweep == ThresholdSweep::kAlways)
      pool->Try(lane, SidesFor(context, lane, !rule),
                {.step = step, .threshold = theta, .consistent_sides = !rule, .other_side_rule = true});
  }
}

void Repair(const PipelineContext& context, const std::vector<int>& rounded, CandidatePool* pool) {
  const PipelineSettings& settings = context.settings;
  const formulation::Instance& instance = context.instance;
  const bool usable = context.relaxed.usable;
  if (usable && settings.threshold_sweep == ThresholdSweep::kRepair) Sweep(context, rounded, CandidateStep::kR1, pool);
  if (pool->has_plan()) return;
  // R2: keep the current lane, one side per run (the step-0 side: no vehicle in the ego's lane
  // can be passed without leaving it).
  const std::vector<int> keep(instance.horizon, instance.ego.lane);
  if (!context.budget.Expired() &&
      pool->Try(keep, SidesFor(context, keep, true),
                {.step = CandidateStep::kR2, .consistent_sides = true, .other_side_rule = !settings.consistent_sides,
                 .start_lane = instance.ego.lane}))
    return;
  // R3: back to the own lane from step t on, first t first.
  const double prefix_threshold = usable ? settings.threshold : NAN;
  for (int t = 1; t <= instance.horizon && !context.budget.Expired(); ++t) {
    std::vector<int> lane = rounded;
    std::fill(lane.begin() + (t - 1), lane.end(), kOwnLane);
    if (lane == keep) continue;                // R2 tried it
    if (usable && lane == rounded) continue;  // the rounded point, already polished
    if (pool->Try(lane, SidesFor(context, lane, settings.consistent_sides),
                  {.step = CandidateStep::kR3, .threshold = prefix_threshold,
                   .consistent_sides = settings.consistent_sides, .return_step = t}))
      return;
  }
}

}  // namespace overtake::rounding
