// Number text: reads back as the same double, fewest digits, integers without exponent, and
// the same text as the formatters it replaced (sim's to_chars Num, the sweep's %.15g).
#include "io/number_text.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

namespace overtake::io {
namespace {

double FromChars(const std::string& text) {
  double x = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  EXPECT_EQ(ec, std::errc()) << text;
  EXPECT_EQ(end, text.data() + text.size()) << text;
  return x;
}

// What sim/outputs.cc's Num() wrote: std::to_chars' shortest form, fixed or scientific.
std::string ShortestToChars(double x) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

// Significant digits of a number's text: "0.00120" and "1.2e-03" have 2, "100000" has 1.
int SignificantDigits(const std::string& text) {
  std::string digits;
  for (char c : text.substr(0, text.find('e'))) {
    if (c >= '0' && c <= '9') digits += c;
  }
  const auto first = digits.find_first_not_of('0');
  if (first == std::string::npos) return 1;
  return static_cast<int>(digits.find_last_not_of('0') - first + 1);
}

std::string Printf(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

TEST(NumberText, AsTodaysOutputs) {
  EXPECT_EQ(NumberText(1), "1");
  EXPECT_EQ(NumberText(0.1), "0.1");
  EXPECT_EQ(NumberText(1e-7), "1e-07");
  EXPECT_EQ(NumberText(123456789.0), "123456789");
  EXPECT_EQ(NumberText(0), "0");
  EXPECT_EQ(NumberText(-2.5), "-2.5");
  EXPECT_EQ(NumberText(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(NumberText(15.100000000857145), "15.100000000857145");
  EXPECT_EQ(NumberText(2.5e20), "2.5e+20");
  EXPECT_EQ(NumberText(1.5e-5), "1.5e-05");
  EXPECT_EQ(NumberText(0.0001), "0.0001");  // %.15g's form (to_chars alone gives 1e-04)
  EXPECT_EQ(NumberText(100000), "100000");  // (to_chars alone gives 1e+05)
  EXPECT_EQ(NumberText(1e15), "1e+15");
  EXPECT_EQ(NumberText(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(NumberText(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(NumberText(std::nan("")), "nan");
}

TEST(NumberText, RandomDoublesReadBackExactlyWithTheFewestDigits) {
  std::mt19937_64 bits(20240917);
  for (int i = 0; i < 200000; ++i) {
    const double x = std::bit_cast<double>(bits());
    if (!std::isfinite(x)) continue;
    const std::string text = NumberText(x);
    ASSERT_EQ(FromChars(text), x) << text;
    ASSERT_EQ(std::strtod(text.c_str(), nullptr), x) << text;
    char sci[64];
    const std::string shortest(sci, std::to_chars(sci, sci + sizeof sci, x, std::chars_format::scientific).ptr);
    ASSERT_EQ(SignificantDigits(text), SignificantDigits(shortest)) << text << " vs " << shortest;
  }
}

TEST(NumberText, ValuesOfEveryMagnitudeReadBackExactly) {
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  for (int e = -320; e <= 306; ++e) {
    for (int i = 0; i < 50; ++i) {
      const double x = mantissa(engine) * std::pow(10.0, e);
      ASSERT_EQ(FromChars(NumberText(x)), x) << NumberText(x);
    }
  }
  EXPECT_EQ(FromChars(NumberText(std::numeric_limits<double>::denorm_min())), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(FromChars(NumberText(std::numeric_limits<double>::max())), std::numeric_limits<double>::max());
}

TEST(NumberText, IntegersBelow1e15HaveNoExponent) {
  std::mt19937_64 engine(11);
  for (long long i : {0LL, 1LL, -1LL, 10LL, 100000LL, 1000000LL, 20000000LL, 999999999999999LL, -999999999999999LL})
    EXPECT_EQ(NumberText(static_cast<double>(i)), std::to_string(i));
  for (int k = 0; k < 100000; ++k) {
    const long long i = static_cast<long long>(engine() % 1999999999999999ULL) - 999999999999999LL;
    ASSERT_EQ(NumberText(static_cast<double>(i)), std::to_string(i));
  }
}

TEST(NumberText, SameAsPercent15gWhenThatReadsBack) {
  std::mt19937_64 engine(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 18), digits(1, 15);
  for (int k = 0; k < 100000; ++k) {
    // A value with at most 15 significant digits, as people write them in configs.
    const double x = std::strtod(Printf(("%." + std::to_string(digits(engine)) + "g").c_str(),
                                        unit(engine) * std::pow(10.0, exponent(engine))).c_str(), nullptr);
    const std::string g15 = Printf("%.15g", x);
    ASSERT_EQ(std::strtod(g15.c_str(), nullptr), x);
    ASSERT_EQ(NumberText(x), g15);
  }
}

TEST(NumberText, SameAsShortestToCharsFrom1em3To1e5) {
  // The range of the times, positions and speeds in a run's CSV files: their text is as before.
  std::mt19937_64 bits(17);
  std::uniform_real_distribution<double> log10(-3.0, 5.0);
  for (int k = 0; k < 200000; ++k) {
    double x = std::pow(10.0, log10(bits));
    if (k % 2) x = std::strtod(Printf(("%." + std::to_string(1 + k % 17) + "g").c_str(), x).c_str(), nullptr);
    if (x < 1e-3 || x >= 1e5) continue;
    ASSERT_EQ(NumberText(x), ShortestToChars(x));
    ASSERT_EQ(NumberText(-x), ShortestToChars(-x));
  }
}

}  // namespace
}  // namespace overtake::io
