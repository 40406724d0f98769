// SUMO vehicle types of the run (additional file): HDVs (Krauss + LC2013) and CAVs.
#pragma once

#include <string>

#include "sim/settings.h"

namespace overtake::sim {

inline constexpr const char* kHdvType = "hdv";
inline constexpr const char* kCavType = "cav";

// HDV: Krauss with driver imperfection sigma (a new dawdling draw every sigmaStep s, so
// that it acts at 0.1 s steps), LC2013 lane changes, accel 2.6, decel 4.5 m/s².
// Each HDV's desired speed is its own maxSpeed, drawn per vehicle (HdvDesiredSpeed);
// the type's speedFactor is 1 with no deviation so the speed limit does not cap it first.
// CAV: length cav.length, accel A_max, decel |A_min|, sigma 0; controlled by the MI-MPC.
// Also defines the routes r_ab (edge AB) and r_ba (edge BA).
std::string VehicleTypesXml(const SimulationSettings& settings);

// Desired (maximum) speed of one HDV from a standard normal draw g:
//   v_d = hdv_speed * hdv_calibration * (1 + hdv_speed_dev * clamp(g, -2, 2)).
double HdvDesiredSpeed(const TrafficSettings& traffic, double g);

}  // namespace overtake::sim
