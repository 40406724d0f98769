#include "experiments/report/seed_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace overtake::experiments {

double StudentT975(int df) {
  static constexpr double kTable[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                      2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                      2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df < 1) return std::numeric_limits<double>::quiet_NaN();
  if (df <= 30) return kTable[df - 1];
  const double z = 1.959964;
  return z + (z * z * z + z) / (4.0 * df);
}

SeedStatistics Summarize(const std::vector<double>& values) {
  std::vector<double> x;
  for (double v : values) {
    if (!std::isnan(v)) x.push_back(v);
  }
  SeedStatistics s;
  s.n = static_cast<int>(x.size());
  if (x.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.mean = s.lo = s.hi = s.min = s.max = nan;
    return s;
  }
  double sum = 0.0;
  for (double v : x) sum += v;
  s.mean = sum / s.n;
  s.min = *std::min_element(x.begin(), x.end());
  s.max = *std::max_element(x.begin(), x.end());
  s.lo = s.hi = s.mean;
  if (s.n >= 2) {
    double ss = 0.0;
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    const double half = StudentT975(s.n - 1) * std::sqrt(ss / (s.n - 1)) / std::sqrt(static_cast<double>(s.n));
    s.lo = s.mean - half;
    s.hi = s.mean + half;
  }
  return s;
}

Band ShownBand(const SeedStatistics& s) {
  return s.n >= kMinSeedsForInterval ? Band{s.lo, s.hi} : Band{s.min, s.max};
}

const char* BandName(int n) { return n >= kMinSeedsForInterval ? "95% t-interval over seeds" : "min-max over seeds"; }

}  // namespace overtake::experiments
