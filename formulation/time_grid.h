// The time grid: a run's clock advances in SUMO steps, its controller in periods Ts of whole
// steps, and its plans in steps of Ts. Times are seconds in doubles, so k periods are k Ts only
// up to rounding: 3 x 0.1 = 0.30000000000000004 and 0.6 / 0.2 = 2.9999999999999996. Every
// conversion of a duration to a count of periods (or steps) goes through WholePeriods, which
// rounds to the nearest count, never truncates; every "no later than" between two times on the
// grid goes through AtOrBefore, with a tolerance far below any step and far above rounding.
#pragma once

#include <cmath>

namespace overtake::formulation {

// |t - t'| below this is the same instant: rounding errors of sums of steps are ~1e-15 s.
inline constexpr double kTimeTolerance = 1e-9;

// The whole number k of periods nearest to `duration`: k = round(duration / period).
inline long WholePeriods(double duration, double period) { return std::lround(duration / period); }

// True when `duration` is a whole number of periods, to within kTimeTolerance of a period.
inline bool IsWholePeriods(double duration, double period) {
  const double r = duration / period;
  return std::fabs(r - std::round(r)) <= kTimeTolerance;
}

// The time of SUMO step k: the double nearest the decimal k x step (to the ns), so that the
// loop's times are the ones a config or a CSV reader writes (0.3, not 0.30000000000000004).
inline double StepTime(long k, double step) { return std::round(static_cast<double>(k) * step * 1e9) / 1e9; }

// t <= limit on the grid: true also when t is later by a rounding error only.
inline bool AtOrBefore(double t, double limit) { return t <= limit + kTimeTolerance; }

}  // namespace overtake::formulation
