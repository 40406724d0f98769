#include "formulation/plan.h"

namespace overtake::formulation {

std::vector<double> EgoPositions(const Instance& instance, const std::vector<double>& u) {
  std::vector<double> s(u.size() + 1);
  s[0] = instance.ego.s;
  double previous = instance.ego.v;
  for (std::size_t j = 1; j <= u.size(); ++j) {
    s[j] = s[j - 1] + instance.dt * (previous + u[j - 1]) / 2.0;
    previous = u[j - 1];
  }
  return s;
}

double Objective(const Instance& instance, const Plan& plan) {
  const Weights& w = instance.weights;
  double total = 0.0;
  double previous = instance.ego.v;
  for (std::size_t k = 0; k < plan.u.size(); ++k) {
    const double du = plan.u[k] - previous;
    total += -w.speed * plan.u[k] + w.lane * plan.lane[k] + w.smooth * du * du;
    previous = plan.u[k];
  }
  return total;
}

}  // namespace overtake::formulation
