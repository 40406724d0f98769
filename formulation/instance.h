// The overtaking MI-MPC instance (format overtake-miqp/1), exactly as docs/formulation.md
// defines it. This is all a solver backend ever sees.
#pragma once

#include <string>
#include <vector>

namespace overtake::formulation {

// Lane index: 0 is the ego's own (original) lane, 1 the oncoming lane.
inline constexpr int kOwnLane = 0;
inline constexpr int kOncomingLane = 1;

struct Limits {
  double v_max = 20.0;  // speed limit v̄, m/s, > 0
  double a_max = 4.0;   // max acceleration A_max, m/s², > 0
  double a_min = -9.0;  // max deceleration A_min, m/s², < 0
};

struct Weights {
  double speed = 1.0;   // γ1: reward per m/s of commanded speed and step
  double lane = 2.0;    // γ2: cost per step spent in the oncoming lane
  double smooth = 0.5;  // γ3: cost per (m/s)² of speed change between steps
};

struct Margins {
  double nominal = 10.0;   // M0, m
  double velocity = 5.0;   // Mv, m (scaled by v̂/v̄)
  double accel = 5.0;      // Ma, m (scaled by |Δv̂|/(Ts A_max))
  double lane = 10.0;      // Ml, m (scaled by speeds/v̄, oncoming vehicles only)
};

struct Ego {
  double s = 0.0;       // position s0, m
  double v = 0.0;       // speed v0 = u(0), m/s, >= 0 (may exceed v̄)
  int lane = kOwnLane;  // lane l0 = D(0)
  double length = 5.0;  // Le, m, > 0
};

struct Vehicle {
  std::string id;         // free-form identifier (not used by the problem)
  int lane = kOwnLane;    // λp
  double length = 5.0;    // Lp, m, > 0
  std::vector<double> s;  // predicted positions ŝp(0..H) on the ego's axis, m
  std::vector<double> v;  // predicted speeds v̂p(0..H), m/s, >= 0
};

struct Instance {
  int horizon = 20;  // H, steps
  double dt = 0.5;   // Ts, s
  Limits limits;
  Weights weights;
  Margins margins;
  Ego ego;
  std::vector<Vehicle> vehicles;

  // Data-only part of the safety margin of vehicle p at step j (1 <= j <= H):
  //   mp(j) = M0 + (Mv/v̄) v̂p(j) + (Ma/A_max) |v̂p(j) - v̂p(j-1)| / Ts + [λp = 1] (Ml/v̄) v̂p(j)
  double DataMargin(int p, int j) const;

  // Half-width of the forbidden interval around ŝp(j) without the ego-speed term:
  //   Lp + mp(j).  (C3)/(C4) read |ŝp(j) - s(j)| >= Clearance(p, j) [+ EgoSpeedFactor() u(j)].
  double Clearance(int p, int j) const { return vehicles[p].length + DataMargin(p, j); }

  // Ml / v̄: the factor of u(j) in (C4)'s margin (oncoming vehicles only).
  double EgoSpeedFactor() const { return margins.lane / limits.v_max; }
};

}  // namespace overtake::formulation
