#include "sim/network.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"

namespace overtake::sim {

std::filesystem::path BuildNetwork(const RoadSettings& road, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::ostringstream nod, edg;
  nod.precision(17);
  edg.precision(17);
  nod << "<nodes>\n"
      << "  <node id=\"A\" x=\"0\" y=\"0\" type=\"priority\"/>\n"
      << "  <node id=\"B\" x=\"" << road.length << "\" y=\"0\" type=\"priority\"/>\n"
      << "</nodes>\n";
  for (const char* e : {kEdgeForward, kEdgeBackward}) {
    const bool fwd = std::string(e) == kEdgeForward;
    edg << "  <edge id=\"" << e << "\" from=\"" << (fwd ? "A" : "B") << "\" to=\"" << (fwd ? "B" : "A")
        << "\" numLanes=\"1\" speed=\"" << road.speed_limit << "\" width=\"" << road.lane_width << "\"/>\n";
  }
  io::AtomicWriteFile(dir / "road.nod.xml", nod.str());
  io::AtomicWriteFile(dir / "road.edg.xml", "<edges>\n" + edg.str() + "</edges>\n");
  const std::filesystem::path net = dir / "road.net.xml";
  const std::string cmd = "netconvert --no-warnings true --opposites.guess true --no-turnarounds true"
                          " --offset.disable-normalization true --junctions.corner-detail 0"
                          " --node-files '" + (dir / "road.nod.xml").string() +
                          "' --edge-files '" + (dir / "road.edg.xml").string() + "' --output-file '" +
                          net.string() + "' > '" + (dir / "netconvert.log").string() + "' 2>&1";
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error("netconvert failed; see " + (dir / "netconvert.log").string());
  return net;
}

}  // namespace overtake::sim
