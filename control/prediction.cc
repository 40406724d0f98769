#include "control/prediction.h"

#include <algorithm>

namespace overtake::control {

double RegressionSlope(const std::vector<double>& y) {
  const int n = static_cast<int>(y.size());
  if (n < 2) return 0.0;
  const double kbar = (n - 1) / 2.0;
  double ybar = 0.0;
  for (double v : y) ybar += v;
  ybar /= n;
  double num = 0.0, den = 0.0;
  for (int k = 0; k < n; ++k) {
    num += (k - kbar) * (y[k] - ybar);
    den += (k - kbar) * (k - kbar);
  }
  return num / den;
}

std::vector<double> PredictSpeeds(const std::vector<double>& memory, double v_now, double v_max, int horizon,
                                  int accel_horizon) {
  const double m = RegressionSlope(memory);
  std::vector<double> v(horizon + 1);
  v[0] = std::max(0.0, v_now);
  for (int j = 1; j <= horizon; ++j)
    v[j] = j <= accel_horizon ? std::clamp(v[j - 1] + m, 0.0, v_max) : v[j - 1];
  return v;
}

std::vector<double> PredictPositions(double s0, double sign, const std::vector<double>& speeds, double dt) {
  std::vector<double> s(speeds.size());
  if (speeds.empty()) return s;
  s[0] = s0;
  for (size_t j = 1; j < speeds.size(); ++j) s[j] = s[j - 1] + sign * dt * (speeds[j - 1] + speeds[j]) / 2.0;
  return s;
}

}  // namespace overtake::control
