// Velocity and position prediction of a tracked vehicle (paper eq. velEstimation, posEstimation).
#pragma once

#include <vector>

namespace overtake::control {

// Least-squares slope of samples y_0..y_{n-1} taken one step apart:
//   m = Σ (k - k̄)(y_k - ȳ) / Σ (k - k̄)²,  in units of y per step; 0 when n < 2.
double RegressionSlope(const std::vector<double>& samples);

// Predicted speeds v̂(0..H):
//   v̂(0) = v_now,
//   v̂(j) = clamp(v̂(j-1) + m, 0, v̄)   for 0 < j <= H_a   (m: RegressionSlope(memory), per step)
//   v̂(j) = v̂(j-1)                     for H_a < j <= H.
// The paper writes the increment as m·j; with m a per-step slope, m·j would make the
// speed grow quadratically, so the increment here is m per step (docs/decisions/sim.md).
// The memory is sampled once per controller period Ts, so a step of the memory is one
// prediction step.
std::vector<double> PredictSpeeds(const std::vector<double>& memory, double v_now, double v_max, int horizon,
                                  int accel_horizon);

// Predicted positions ŝ(0..H) on the ego's axis by the trapezoid rule:
//   ŝ(0) = s0,  ŝ(j) = ŝ(j-1) + sign Ts (v̂(j-1) + v̂(j)) / 2,
// sign = +1 for a vehicle travelling with the ego, -1 for an oncoming one.
std::vector<double> PredictPositions(double s0, double sign, const std::vector<double>& speeds, double dt);

}  // namespace overtake::control
