// What the simulation knows about the road at one instant, independent of SUMO:
// vehicles on one global axis, and the conversion into a CAV's own frame.
#pragma once

#include <string>
#include <vector>

namespace overtake::control {

// Direction of travel: kForward drives A -> B (+x), kBackward B -> A (-x).
inline constexpr int kForward = 0;
inline constexpr int kBackward = 1;

struct VehicleState {
  std::string id;
  bool cav = false;
  int dir = kForward;     // direction of travel
  double x = 0.0;         // front bumper on the global axis (A at 0, B at road length), m
  double speed = 0.0;     // m/s, >= 0, along its direction of travel
  double length = 5.0;    // m
  bool opposite = false;  // driving in the other direction's lane (overtaking)
};

using Scene = std::vector<VehicleState>;

// Physical lane: 0 is the A->B lane, 1 the B->A lane;  lane = dir XOR opposite.
inline int PhysicalLane(const VehicleState& v) { return v.dir ^ (v.opposite ? 1 : 0); }

// +1 for A->B travel, -1 for B->A: dx/dt = DirSign(dir) * speed.
inline double DirSign(int dir) { return dir == kForward ? 1.0 : -1.0; }

// A CAV's own frame: s = x (forward) or s = L - x (backward), so that s grows along its
// direction of travel; lanes are 0 = its original lane, 1 = the oncoming lane.
struct Frame {
  int dir = kForward;
  double road_length = 2000.0;

  double S(double x) const { return dir == kForward ? x : road_length - x; }
  double X(double s) const { return dir == kForward ? s : road_length - s; }
  // The road left ahead of x in this frame's direction, m.
  double ToRoadEnd(double x) const { return road_length - S(x); }
  // Lane of a vehicle in this frame: 0 when it is in the frame owner's direction lane.
  int Lane(const VehicleState& v) const { return PhysicalLane(v) == dir ? 0 : 1; }
  // The reference point handed to the MI-MPC: the vehicle's forward-most point in this
  // frame. A same-direction vehicle's front bumper is S(x); an opposite-direction vehicle's
  // front faces the ego, so its body spans [S(x), S(x) + length] and the point is S(x) + length.
  // With it, |ŝp - s| >= Lp + m keeps a bumper-to-bumper gap >= m to a vehicle ahead.
  double Reference(const VehicleState& v) const { return S(v.x) + (v.dir == dir ? 0.0 : v.length); }
  // ds/dt of a vehicle in this frame: +speed when it travels with the frame owner, else -speed.
  double Velocity(const VehicleState& v) const { return v.dir == dir ? v.speed : -v.speed; }
};

// Body interval [rear, front] of a vehicle on the global axis.
inline double RearX(const VehicleState& v) { return v.x - DirSign(v.dir) * v.length; }

}  // namespace overtake::control
