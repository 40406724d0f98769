// Statistics of one metric over the seeds of a grid point: mean, a 95% confidence
// interval for the mean, and the range.
#pragma once

#include <vector>

namespace overtake::experiments {

struct SeedStatistics {
  int n = 0;            // values that were numbers (NaN ones are left out)
  double mean = 0.0;    // x̄ = Σ x_i / n
  double lo = 0.0;      // x̄ - t s / √n  (x̄ when n < 2)
  double hi = 0.0;      // x̄ + t s / √n
  double min = 0.0;
  double max = 0.0;
};

// t_{0.975, df}, the two-sided 95% Student quantile with df degrees of freedom: the
// table for df <= 30, else the expansion z + (z³ + z) / (4 df) with z = 1.959964.
double StudentT975(int df);

// Over the numbers in `values`: mean, interval x̄ ± t_{0.975, n-1} s / √n with the sample
// standard deviation s = √(Σ (x_i - x̄)² / (n - 1)), min and max. All NaN when n = 0.
SeedStatistics Summarize(const std::vector<double>& values);

// The band the figures and report.md show around the mean: the 95% t-interval [lo, hi]
// when n >= kMinSeedsForInterval, else the range [min, max] (with two seeds t(0.975, 1) =
// 12.7 makes the interval about nine ranges wide, which says nothing).
inline constexpr int kMinSeedsForInterval = 3;
struct Band {
  double lo, hi;
};
Band ShownBand(const SeedStatistics& s);
// "95% t-interval over seeds" or "min-max over seeds", for n values.
const char* BandName(int n);

}  // namespace overtake::experiments
