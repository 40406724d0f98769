#include "control/virtual_obstacles.h"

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

void AddUnseenOncoming(formulation::Instance& in, double sight, double speed, const std::string& id) {
  formulation::Vehicle v;
  v.id = id;
  v.lane = formulation::kOncomingLane;
  v.length = kWallLength;
  for (int j = 0; j <= in.horizon; ++j) {
    v.s.push_back(in.ego.s + sight + kWallLength - speed * in.dt * j);
    v.v.push_back(speed);
  }
  in.vehicles.push_back(std::move(v));
}

}  // namespace overtake::control
