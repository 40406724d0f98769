#include "experiments/report/seed_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/distributions/students_t.hpp>

namespace overtake::experiments {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kZ975 = 1.959963984540054;  // the standard normal 0.975 quantile

std::vector<double> Numbers(const std::vector<double>& values) {
  std::vector<double> x;
  for (double v : values)
    if (!std::isnan(v)) x.push_back(v);
  return x;
}

void SetRange(const std::vector<double>& x, SeedStatistics& s) {
  s.min = x.empty() ? kNan : *std::min_element(x.begin(), x.end());
  s.max = x.empty() ? kNan : *std::max_element(x.begin(), x.end());
}

}  // namespace

double StudentT975(int df) {
  if (df < 1) return kNan;
  return boost::math::quantile(boost::math::complement(boost::math::students_t(df), 0.025));
}

SeedStatistics Summarize(const std::vector<double>& values, double floor) {
  const std::vector<double> x = Numbers(values);
  SeedStatistics s;
  s.n = static_cast<int>(x.size());
  if (x.empty()) {
    s.mean = s.lo = s.hi = s.min = s.max = kNan;
    return s;
  }
  double sum = 0.0;
  for (double v : x) sum += v;
  s.mean = sum / s.n;
  SetRange(x, s);
  s.lo = s.hi = s.mean;
  if (s.n >= 2) {
    double ss = 0.0;
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    const double half = StudentT975(s.n - 1) * std::sqrt(ss / (s.n - 1)) / std::sqrt(static_cast<double>(s.n));
    s.lo = std::max(floor, s.mean - half);
    s.hi = s.mean + half;
  }
  return s;
}

SeedStatistics PooledProportion(const std::vector<double>& successes, const std::vector<double>& trials) {
  SeedStatistics s;
  s.kind = IntervalKind::kWilson;
  double k = 0.0, n = 0.0;
  std::vector<double> ratios;
  for (std::size_t i = 0; i < successes.size() && i < trials.size(); ++i) {
    if (std::isnan(successes[i]) || std::isnan(trials[i]) || trials[i] <= 0) continue;
    k += successes[i];
    n += trials[i];
    ratios.push_back(successes[i] / trials[i]);
  }
  s.n = static_cast<int>(n);
  SetRange(ratios, s);
  if (n <= 0) {
    s.mean = s.lo = s.hi = kNan;
    return s;
  }
  const double p = k / n, z2 = kZ975 * kZ975;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = kZ975 * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n);
  s.mean = p;
  s.lo = std::max(0.0, centre - half);
  s.hi = std::min(1.0, centre + half);
  return s;
}

Band ShownBand(const SeedStatistics& s) {
  if (s.kind == IntervalKind::kWilson || s.n >= kMinSeedsForInterval) return Band{s.lo, s.hi};
  return Band{s.min, s.max};
}

const char* BandName(const SeedStatistics& s) {
  return s.kind == IntervalKind::kWilson ? "95% Wilson interval" : BandName(s.n);
}

const char* BandName(int n) { return n >= kMinSeedsForInterval ? "95% t-interval over seeds" : "min-max over seeds"; }

}  // namespace overtake::experiments
