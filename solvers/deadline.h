// A wall-clock deadline for a solve.
#pragma once

#include <chrono>
#include <cmath>

namespace overtake::solvers {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  // A deadline `limit_ms` from now; infinite (or huge) limits never expire.
  explicit Deadline(double limit_ms) : start_(Clock::now()) {
    if (std::isfinite(limit_ms) && limit_ms < 1e12)
      end_ = start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(limit_ms));
    else
      end_ = Clock::time_point::max();
  }

  bool Expired() const { return end_ != Clock::time_point::max() && Clock::now() >= end_; }
  double ElapsedMs() const { return std::chrono::duration<double, std::milli>(Clock::now() - start_).count(); }

 private:
  Clock::time_point start_;
  Clock::time_point end_;
};

}  // namespace overtake::solvers
