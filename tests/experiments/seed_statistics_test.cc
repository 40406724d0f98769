// Mean and 95% t-interval over seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "experiments/report/seed_statistics.h"

namespace overtake::experiments {
namespace {

TEST(SeedStatistics, StudentQuantiles) {
  // Exact quantiles (R: qt(0.975, df)).
  EXPECT_NEAR(StudentT975(1), 12.706204736174705, 1e-9);
  EXPECT_NEAR(StudentT975(2), 4.302652729749464, 1e-9);
  EXPECT_NEAR(StudentT975(4), 2.776445105197793, 1e-9);
  EXPECT_NEAR(StudentT975(30), 2.042272456301238, 1e-9);
  EXPECT_NEAR(StudentT975(120), 1.979930405052777, 1e-9);
  EXPECT_TRUE(std::isnan(StudentT975(0)));
}

TEST(SeedStatistics, MeanAndInterval) {
  // x = 11, 12, 13: mean 12, s = 1, half width t(0.975, 2) * 1 / sqrt(3) = 4.3027 / 1.7320508.
  const SeedStatistics s = Summarize({11, 12, 13});
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(s.mean, 12.0);
  EXPECT_NEAR(s.hi - s.mean, StudentT975(2) / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(s.mean - s.lo, StudentT975(2) / std::sqrt(3.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.min, 11.0);
  EXPECT_DOUBLE_EQ(s.max, 13.0);
}

TEST(SeedStatistics, OneValueHasAPointInterval) {
  const SeedStatistics s = Summarize({0.7});
  EXPECT_EQ(s.n, 1);
  EXPECT_DOUBLE_EQ(s.lo, 0.7);
  EXPECT_DOUBLE_EQ(s.hi, 0.7);
}

TEST(SeedStatistics, NanValuesAreLeftOut) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const SeedStatistics s = Summarize({nan, 4, 6});
  EXPECT_EQ(s.n, 2);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_TRUE(std::isnan(Summarize({nan}).mean));
  EXPECT_EQ(Summarize({}).n, 0);
}

TEST(SeedStatistics, TheIntervalOfANonNegativeMetricIsClippedAtZero) {
  // 0, 0, 3: mean 1, s = √3, half width 4.30 > 1: the lower end would be -3.3.
  const SeedStatistics s = Summarize({0, 0, 3});
  EXPECT_DOUBLE_EQ(s.lo, 0.0);
  EXPECT_NEAR(s.hi, 1 + StudentT975(2) * std::sqrt(3.0) / std::sqrt(3.0), 1e-12);
  EXPECT_LT(Summarize({0, 0, 3}, -1e9).lo, -3.0);  // no floor: the plain interval
}

TEST(PooledProportion, WilsonIntervalOfThePooledRatio) {
  // 3 seeds: 8/10, 9/10, 0/0 (no attempts: left out): 17/20 = 0.85. Wilson (z = 1.96):
  // centre (0.85 + 1.9208/20) / (1 + 3.8415/20) = 0.79336, half 1.96 √(0.006375 + 0.0024) / 1.19207.
  const SeedStatistics s = PooledProportion({8, 9, 0}, {10, 10, 0});
  EXPECT_EQ(s.kind, IntervalKind::kWilson);
  EXPECT_EQ(s.n, 20);
  EXPECT_DOUBLE_EQ(s.mean, 0.85);
  EXPECT_NEAR(s.lo, 0.6396, 5e-4);  // R: binom::binom.wilson(17, 20): 0.6396 - 0.9476
  EXPECT_NEAR(s.hi, 0.9476, 5e-4);
  EXPECT_DOUBLE_EQ(s.min, 0.8);
  EXPECT_DOUBLE_EQ(s.max, 0.9);
  const Band band = ShownBand(s);  // the Wilson interval, whatever the number of seeds
  EXPECT_DOUBLE_EQ(band.lo, s.lo);
  EXPECT_STREQ(BandName(s), "95% Wilson interval");
  // All successes: the interval stays inside [0, 1]; no attempts at all: NaN.
  const SeedStatistics all = PooledProportion({5}, {5});
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  EXPECT_GT(all.lo, 0.5);
  EXPECT_LT(all.lo, 1.0);
  EXPECT_TRUE(std::isnan(PooledProportion({0}, {0}).mean));
}

}  // namespace
}  // namespace overtake::experiments
