#include "control/virtual_obstacles.h"

#include <algorithm>

namespace overtake::control {
namespace {

// A standing body of length W in `lane`, 3 W ahead of the ego at every step (no effect).
formulation::Vehicle InertWall(const formulation::Instance& in, int lane, const std::string& id) {
  formulation::Vehicle w;
  w.id = id;
  w.lane = lane;
  w.length = kWallLength;
  w.s.assign(in.horizon + 1, InertPosition(in));
  w.v.assign(in.horizon + 1, 0.0);
  return w;
}

}  // namespace

int FirstPresentStep(const formulation::Instance& in, const formulation::Vehicle& v) {
  int j = 0;
  while (j <= in.horizon && IsInert(in, v.s[j])) ++j;
  return j;
}

int LastPresentStep(const formulation::Instance& in, const formulation::Vehicle& v) {
  int j = in.horizon;
  while (j >= 0 && IsInert(in, v.s[j])) --j;
  return j;
}

void RemoveObstacles(formulation::Instance& in, const std::string& id) {
  std::erase_if(in.vehicles, [&](const formulation::Vehicle& v) { return v.id == id; });
}

void CloseOncomingLane(formulation::Instance& in, int first, int last, const std::string& id) {
  formulation::Vehicle w = InertWall(in, formulation::kOncomingLane, id);
  for (int j = std::max(1, first); j <= last && j <= in.horizon; ++j) w.s[j] = in.ego.s;
  in.vehicles.push_back(std::move(w));
}

void ForbidOwnLaneBehind(formulation::Instance& in, int step, double front, const std::string& id) {
  formulation::Vehicle w = InertWall(in, formulation::kOwnLane, id);
  // Data margin of a standing body in the own lane: mw = M0 (v̂ = 0, no lane term).
  w.s[step] = front - kWallLength - in.margins.nominal;
  in.vehicles.push_back(std::move(w));
}

void CloseOwnLaneBeyond(formulation::Instance& in, double limit, const std::string& id) {
  formulation::Vehicle w = InertWall(in, formulation::kOwnLane, id);
  for (int j = 1; j <= in.horizon; ++j) w.s[j] = limit + kWallLength;
  in.vehicles.push_back(std::move(w));
}

void CapFirstSpeed(formulation::Instance& in, double u_max, const std::string& id) {
  if (in.horizon < 1) return;
  const double half = in.dt / 2, lane_term = in.margins.lane / in.limits.v_max;
  formulation::Vehicle own = InertWall(in, formulation::kOwnLane, id);
  own.s[1] = in.ego.s + half * (in.ego.v + u_max) + kWallLength + in.margins.nominal;
  formulation::Vehicle other = InertWall(in, formulation::kOncomingLane, id);
  other.s[1] = in.ego.s + half * in.ego.v + u_max * (half + lane_term) + kWallLength + in.margins.nominal;
  in.vehicles.push_back(std::move(own));
  in.vehicles.push_back(std::move(other));
}

void AddUnseenOncoming(formulation::Instance& in, const UnseenReach& reach, const std::string& id,
                       const formulation::Vehicle* behind) {
  formulation::Vehicle v;
  v.id = id;
  v.lane = formulation::kOncomingLane;
  v.length = kWallLength;
  for (int j = 0; j <= in.horizon; ++j) {
    double near = in.ego.s + reach.Near(in.dt * j);
    if (behind) near = std::max(near, behind->s[j]);
    v.s.push_back(near + kWallLength);
    v.v.push_back(std::max(reach.speed, reach.fast_speed));
  }
  in.vehicles.push_back(std::move(v));
}

}  // namespace overtake::control
