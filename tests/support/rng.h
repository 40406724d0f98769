// A seeded random source whose streams are the same on every platform and standard
// library: std::mt19937_64 is specified bit for bit, the distributions below are ours
// (std::uniform_real_distribution and friends are implementation-defined).
#pragma once

#include <cstdint>
#include <random>

namespace overtake::test_support {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [lo, hi): lo + (hi - lo) k 2^-53 with k the top 53 bits of one draw.
  double Uniform(double lo, double hi) {
    const double unit = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * unit;
  }
  // Uniform integer in [lo, hi] (hi - lo small, so the modulo bias is negligible).
  int Int(int lo, int hi) {
    return lo + static_cast<int>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool Chance(double probability) { return Uniform(0.0, 1.0) < probability; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace overtake::test_support
