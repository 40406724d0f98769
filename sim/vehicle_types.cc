#include "sim/vehicle_types.h"

#include <algorithm>
#include <sstream>

#include "sim/network.h"

namespace overtake::sim {

std::string VehicleTypesXml(const SimulationSettings& s) {
  std::ostringstream x;
  x.precision(17);
  const TrafficSettings& t = s.traffic;
  x << "<additional>\n";
  x << "  <vType id=\"" << kHdvType << "\" vClass=\"passenger\" length=\"5\" width=\"1.8\" minGap=\"2.5\""
    << " accel=\"2.6\" decel=\"4.5\" emergencyDecel=\"9\" maxSpeed=\"" << HdvDesiredSpeed(t, 0.0) << "\""
    << " speedFactor=\"1\" speedDev=\"0\" carFollowModel=\"Krauss\" sigma=\"" << t.hdv_sigma << "\""
    << " sigmaStep=\"" << t.hdv_sigma_step << "\" tau=\"1\" laneChangeModel=\"LC2013\" color=\"0,0,1\"/>\n";
  x << "  <vType id=\"" << kCavType << "\" vClass=\"passenger\" length=\"" << s.cav.length << "\" width=\""
    << 2 * s.cav.half_width << "\" minGap=\"2.5\" accel=\"" << s.control.limits.a_max << "\" decel=\""
    << -s.control.limits.a_min << "\" emergencyDecel=\"" << -s.control.limits.a_min << "\" maxSpeed=\""
    << s.control.limits.v_max << "\" speedFactor=\"1\" speedDev=\"0\" carFollowModel=\"Krauss\" sigma=\"0\""
    << " tau=\"1\" laneChangeModel=\"LC2013\" color=\"1,0,0\"/>\n";
  x << "  <route id=\"" << kRouteForward << "\" edges=\"" << kEdgeForward << "\"/>\n";
  x << "  <route id=\"" << kRouteBackward << "\" edges=\"" << kEdgeBackward << "\"/>\n";
  x << "</additional>\n";
  return x.str();
}

double HdvDesiredSpeed(const TrafficSettings& t, double g) {
  return t.hdv_speed * t.hdv_calibration * (1.0 + t.hdv_speed_dev * std::clamp(g, -2.0, 2.0));
}

}  // namespace overtake::sim
