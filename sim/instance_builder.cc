#include "sim/instance_builder.h"

#include <algorithm>

#include "sim/prediction.h"

namespace overtake::sim {

formulation::Instance BuildInstance(const VehicleState& ego, const Frame& frame, const std::vector<Selected>& selected,
                                    const SimulationSettings& settings) {
  const ControlSettings& k = settings.control;
  formulation::Instance in;
  in.horizon = k.horizon;
  in.dt = k.period;
  in.limits = k.limits;
  in.weights = k.weights;
  in.margins = k.margins;
  in.ego.s = frame.S(ego.x);
  in.ego.v = std::max(0.0, ego.speed);
  in.ego.lane = frame.Lane(ego);
  in.ego.length = ego.length;
  for (const Selected& c : selected) {
    formulation::Vehicle v;
    v.id = c.track.state.id;
    v.lane = c.lane;
    v.length = c.track.state.length;
    v.v = PredictSpeeds(c.track.speeds, c.track.state.speed, k.limits.v_max, k.horizon, settings.cav.accel_horizon);
    v.s = PredictPositions(c.s0, c.track.state.dir == ego.dir ? 1.0 : -1.0, v.v, k.period);
    in.vehicles.push_back(std::move(v));
  }
  if (k.road_end_wall) {
    formulation::Vehicle wall;
    wall.id = kRoadEndId;
    wall.lane = formulation::kOncomingLane;
    wall.length = 1000.0;
    wall.s.assign(k.horizon + 1, frame.road_length + wall.length);
    wall.v.assign(k.horizon + 1, 0.0);
    in.vehicles.push_back(std::move(wall));
  }
  return in;
}

}  // namespace overtake::sim
