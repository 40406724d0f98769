#include "sim/sumo_options.h"

#include <stdexcept>

#include "io/number_text.h"
#include "sim/sumo_outputs.h"
#include "sim/sumo_ssm.h"

namespace overtake::sim {
namespace {

// The file options that SumoArguments passes: read by SUMO, or written by it.
bool ReadsFile(const std::string& name) { return name == "net-file" || name == "additional-files"; }
bool WritesFile(const std::string& name) {
  if (name == "error-log" || name == "device.ssm.file") return true;
  for (const SumoOutputFile& f : kSumoOutputFiles)
    if ("--" + name == f.option) return true;
  return false;
}

std::string XmlAttribute(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// `path` as SUMO reads it from a config file in `run_dir`: relative to that folder.
std::string RelativeTo(const std::string& path, const std::filesystem::path& run_dir) {
  const std::filesystem::path abs = std::filesystem::absolute(path).lexically_normal();
  return abs.lexically_relative(std::filesystem::absolute(run_dir).lexically_normal()).string();
}

}  // namespace

std::vector<std::string> SumoArguments(const SimulationSettings& s, const std::filesystem::path& net,
                                       const std::filesystem::path& additional,
                                       const std::filesystem::path& run_dir) {
  std::vector<std::string> args = {
      "--net-file", net.string(), "--additional-files", additional.string(),
      "--step-length", std::to_string(s.run.step),
      "--seed", std::to_string(s.run.seed % 2147483647ULL),
      "--collision.action", s.run.collision_action,
      "--collision.mingap-factor", "0",
      "--collision.check-junctions", "true",
      "--time-to-teleport", std::to_string(s.run.time_to_teleport > 0 ? s.run.time_to_teleport : -1),
      "--lanechange.duration", "0",
      "--no-step-log", "true",
      "--no-warnings", "true",
      "--duration-log.disable", "true",
      "--error-log", (run_dir / "sumo-errors.log").string(),
      "--begin", "0",
  };
  // sim.sumo_ssm: SUMO's SSM device and emergency-braking warnings as cross-checks (sim/sumo_ssm.h).
  if (s.run.sumo_ssm)
    for (std::string& a : SumoCrossCheckArguments(run_dir)) args.push_back(std::move(a));
  for (std::string& a : SumoOutputArguments(s.run.sumo_outputs, run_dir)) args.push_back(std::move(a));
  return args;
}

std::string SumoConfigXml(const std::vector<std::string>& arguments, const std::filesystem::path& run_dir,
                          double end) {
  if (arguments.size() % 2 != 0) throw std::invalid_argument("SUMO arguments: expected --name value pairs");
  std::string options, written;
  for (size_t i = 0; i < arguments.size(); i += 2) {
    const std::string& flag = arguments[i];
    if (flag.rfind("--", 0) != 0 || flag.size() < 3)
      throw std::invalid_argument("SUMO arguments: expected a --name, got \"" + flag + "\"");
    const std::string name = flag.substr(2);
    const bool file = ReadsFile(name) || WritesFile(name);
    const std::string value = file ? RelativeTo(arguments[i + 1], run_dir) : arguments[i + 1];
    const std::string element = "<" + name + " value=\"" + XmlAttribute(value) + "\"/>";
    // "--" may not appear inside an XML comment: such a file name is left out of the record.
    if (WritesFile(name)) {
      if (element.find("--") == std::string::npos) written += "        " + element + "\n";
    } else {
      options += "    " + element + "\n";
    }
  }
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += "<!-- The SUMO options of this overtake run: sumo-gui -c run.sumocfg opens its road. Vehicles were\n"
         "     inserted and driven through the SUMO API (overtake simulate): none are in this file. -->\n";
  xml += "<configuration>\n" + options + "    <end value=\"" + io::NumberText(end) + "\"/>\n";
  if (!written.empty())
    xml += "    <!-- Files the run wrote (left out so that reopening does not overwrite them):\n" + written + "    -->\n";
  xml += "</configuration>\n";
  return xml;
}

}  // namespace overtake::sim
