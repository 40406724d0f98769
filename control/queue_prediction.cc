#include "control/queue_prediction.h"

#include <algorithm>

#include "control/virtual_obstacles.h"

namespace overtake::control {

void KeepQueueOrder(const std::vector<Selected>& selected, int ego_dir, double gap, formulation::Instance& in) {
  const int rows = std::min(static_cast<int>(selected.size()), static_cast<int>(in.vehicles.size()));
  for (int lane : {formulation::kOwnLane, formulation::kOncomingLane}) {
    for (bool with_ego : {true, false}) {
      const double sigma = with_ego ? 1.0 : -1.0;
      // This lane and direction, front of the queue first (largest σ ŝ(0)).
      std::vector<int> queue;
      for (int p = 0; p < rows; ++p)
        if (selected[p].lane == lane && (selected[p].track.state.dir == ego_dir) == with_ego) queue.push_back(p);
      std::sort(queue.begin(), queue.end(),
                [&](int a, int b) { return sigma * in.vehicles[a].s[0] > sigma * in.vehicles[b].s[0]; });
      for (size_t k = 1; k < queue.size(); ++k) {
        if (selected[queue[k]].planned) continue;
        const formulation::Vehicle& l = in.vehicles[queue[k - 1]];
        formulation::Vehicle& f = in.vehicles[queue[k]];
        const double clearance = gap + (with_ego ? l.length : f.length);
        for (int j = 1; j <= in.horizon; ++j) {
          // A planned leader out of this lane at step j stands at an inert position: no cap.
          if (IsInert(in, l.s[j])) continue;
          const double limit = sigma * l.s[j] - clearance;  // the largest σ ŝf(j) allowed
          if (sigma * f.s[j] <= limit) continue;
          // Already closer than that now (a measurement, not a prediction): never moved back
          // behind where it was at step j-1.
          f.s[j] = sigma * std::max(limit, sigma * f.s[j - 1]);
          f.v[j] = std::min(f.v[j], l.v[j]);
        }
      }
    }
  }
}

}  // namespace overtake::control
