#include "control/instance_builder.h"

#include <algorithm>

#include "control/prediction.h"
#include "control/queue_prediction.h"

namespace overtake::control {

bool OncomingLaneBlockedByHaltedLeader(const formulation::Instance& in, const std::vector<Selected>& selected,
                                       int ego_dir) {
  if (in.ego.lane != formulation::kOwnLane) return false;
  const Selected* leader = nullptr;
  int index = -1;
  for (int i = 0; i < static_cast<int>(selected.size()) && i < static_cast<int>(in.vehicles.size()); ++i) {
    const Selected& c = selected[i];
    if (c.lane != formulation::kOwnLane || c.z < 0) continue;
    if (!leader || c.z < leader->z) leader = &c, index = i;
  }
  if (!leader || leader->track.state.dir != ego_dir) return false;
  const std::vector<double>& v = in.vehicles[index].v;
  return std::any_of(v.begin(), v.end(), [](double x) { return x < kSumoHaltingSpeed; });
}

formulation::Instance BuildInstance(const VehicleState& ego, const Frame& frame, const std::vector<Selected>& selected,
                                    const ControlSettings& k, int accel_horizon, const PlanMap* plans) {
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
  std::vector<formulation::Vehicle> other_lane;  // planned vehicles' second lane
  for (const Selected& c : selected) {
    if (c.planned && plans) {
      const SharedPlan& plan = plans->at(c.track.state.id);
      if (auto v = PlannedVehicle(plan, frame, c.lane, in)) {
        in.vehicles.push_back(std::move(*v));
        if (auto w = PlannedVehicle(plan, frame, 1 - c.lane, in)) other_lane.push_back(std::move(*w));
        continue;
      }
    }
    formulation::Vehicle v;
    v.id = c.track.state.id;
    v.lane = c.lane;
    v.length = c.track.state.length;
    v.v = PredictSpeeds(c.track.speeds, c.track.state.speed, k.limits.v_max, k.horizon, accel_horizon);
    // A leader in the ego's lane and direction is not predicted to speed up (beyond the paper):
    // extrapolating a start-up in stop-and-go traffic let followers close in on a leader
    // that then braked (docs/decisions/sim.md, "Refused lane changes").
    if (k.cautious_leaders && c.lane == in.ego.lane && c.z >= 0 && c.track.state.dir == ego.dir)
      for (double& x : v.v) x = std::min(x, v.v.front());
    v.s = PredictPositions(c.s0, c.track.state.dir == ego.dir ? 1.0 : -1.0, v.v, k.period);
    in.vehicles.push_back(std::move(v));
  }
  if (k.queue_prediction) KeepQueueOrder(selected, ego.dir, k.safety.min_gap, in);
  for (formulation::Vehicle& w : other_lane) in.vehicles.push_back(std::move(w));
  if (k.halted_leader_block && OncomingLaneBlockedByHaltedLeader(in, selected, ego.dir)) {
    double leader_s = in.ego.s;
    for (const Selected& c : selected)
      if (c.lane == formulation::kOwnLane && c.z >= 0) leader_s = std::max(leader_s, c.s0);
    formulation::Vehicle block;
    block.id = kHaltedLeaderId;
    block.lane = formulation::kOncomingLane;
    const double front = leader_s + 1000.0;
    block.length = front - (in.ego.s - 50.0);
    block.s.assign(k.horizon + 1, front);
    block.v.assign(k.horizon + 1, 0.0);
    in.vehicles.push_back(std::move(block));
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

}  // namespace overtake::control
