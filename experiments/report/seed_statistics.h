// Statistics of one metric over the seeds of a grid point: mean, a 95% confidence
// interval, and the range.
#pragma once

#include <vector>

namespace overtake::experiments {

// Which interval [lo, hi] a SeedStatistics carries.
enum class IntervalKind {
  kStudentT,  // x̄ ± t_{0.975, n-1} s / √n over the per-seed values
  kWilson,    // the Wilson score interval of a pooled binomial proportion (successes / attempts)
};

struct SeedStatistics {
  int n = 0;            // values that were numbers (NaN ones are left out); trials for kWilson
  double mean = 0.0;    // x̄ = Σ x_i / n; for kWilson the pooled proportion k / n
  double lo = 0.0;      // lower end of the interval (the mean when n < 2), clipped to the valid range
  double hi = 0.0;      // upper end
  double min = 0.0;     // over the per-seed values
  double max = 0.0;
  IntervalKind kind = IntervalKind::kStudentT;
};

// t_{0.975, df}, the two-sided 95% Student quantile with df degrees of freedom (Boost.Math,
// exact); NaN for df < 1.
double StudentT975(int df);

// Over the numbers in `values`: mean, interval x̄ ± t_{0.975, n-1} s / √n with the sample
// standard deviation s = √(Σ (x_i - x̄)² / (n - 1)), min and max. All NaN when n = 0. The
// interval is clipped to [floor, +∞): a count, rate, speed or time is never below 0.
SeedStatistics Summarize(const std::vector<double>& values, double floor = 0.0);

// The pooled proportion k / n of `successes` out of `trials` (summed over seeds) with its 95%
// Wilson score interval (p̂ + z²/2n ± z √(p̂(1-p̂)/n + z²/4n²)) / (1 + z²/n), z = 1.959964,
// which stays inside [0, 1] and is honest for few trials and for p̂ near 0 or 1. min and max
// are over the per-seed ratios (seeds without trials left out). All NaN when n = 0.
SeedStatistics PooledProportion(const std::vector<double>& successes, const std::vector<double>& trials);

// The band the figures and report.md show around the mean: the interval [lo, hi] for a
// pooled proportion, or for a t-interval when n >= kMinSeedsForInterval; else the range
// [min, max] (with two seeds t(0.975, 1) = 12.7 makes the interval about nine ranges wide,
// which says nothing).
inline constexpr int kMinSeedsForInterval = 3;
struct Band {
  double lo, hi;
};
Band ShownBand(const SeedStatistics& s);
// What ShownBand shows: "95% Wilson interval" (pooled over seeds), "95% t-interval over
// seeds" or "min-max over seeds".
const char* BandName(const SeedStatistics& s);
// For a per-seed metric over n seeds: "95% t-interval over seeds" or "min-max over seeds".
const char* BandName(int n);

}  // namespace overtake::experiments
