// The SUMO options of one run, built in one place: the world starts SUMO with them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/settings.h"

namespace overtake::sim {

// "--name", "value" pairs (long option names only): the network and additional file, step
// length, seed, collision handling, teleports, logs, and on request the SSM cross-check
// (sim.sumo_ssm), all of them into `run_dir`.
std::vector<std::string> SumoArguments(const SimulationSettings& settings, const std::filesystem::path& net,
                                       const std::filesystem::path& additional,
                                       const std::filesystem::path& run_dir);

}  // namespace overtake::sim
