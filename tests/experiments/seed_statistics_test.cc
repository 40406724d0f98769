// Mean and 95% t-interval over seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "experiments/report/seed_statistics.h"

namespace overtake::experiments {
namespace {

TEST(SeedStatistics, StudentQuantiles) {
  EXPECT_DOUBLE_EQ(StudentT975(1), 12.706);
  EXPECT_DOUBLE_EQ(StudentT975(30), 2.042);
  EXPECT_NEAR(StudentT975(60), 2.000, 0.002);   // tables: 2.000
  EXPECT_NEAR(StudentT975(120), 1.980, 0.002);  // tables: 1.980
  EXPECT_TRUE(std::isnan(StudentT975(0)));
}

TEST(SeedStatistics, MeanAndInterval) {
  // x = 1, 2, 3: mean 2, s = 1, half width t(0.975, 2) * 1 / sqrt(3) = 4.303 / 1.7320508.
  const SeedStatistics s = Summarize({1, 2, 3});
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_NEAR(s.hi - s.mean, 4.303 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(s.mean - s.lo, 4.303 / std::sqrt(3.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 3.0);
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

}  // namespace
}  // namespace overtake::experiments
