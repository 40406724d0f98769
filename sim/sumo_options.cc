#include "sim/sumo_options.h"

#include "sim/sumo_ssm.h"

namespace overtake::sim {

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
  return args;
}

}  // namespace overtake::sim
