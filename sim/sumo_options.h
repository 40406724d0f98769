// The SUMO options of one run, built in one place: the in-process world (libsumo) and the
// sumo-gui world (libtraci) start SUMO with the same list, and run.sumocfg records it, so that
// `sumo-gui -c RUN/run.sumocfg` opens the run's road with the run's settings.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/settings.h"

namespace overtake::sim {

inline constexpr const char* kSumoConfigFileName = "run.sumocfg";

// "--name", "value" pairs (long option names only): the network and additional file, step
// length, seed, collision handling, teleports, logs, and on request the SSM cross-check
// (sim.sumo_ssm) and SUMO's own output files (sim.sumo_outputs), all of them into `run_dir`.
std::vector<std::string> SumoArguments(const SimulationSettings& settings, const std::filesystem::path& net,
                                       const std::filesystem::path& additional,
                                       const std::filesystem::path& run_dir);

// The text of run.sumocfg for `arguments` (as SumoArguments gives them) plus --end = `end`
// (s): one element per option, <name value="..."/>. File options are written relative to
// `run_dir`, where the file goes (SUMO resolves a config file's paths against the file's
// folder), so the run folder can be moved. The options that name files SUMO writes (the error
// log, the SSM file, sim.sumo_outputs) are only recorded in a comment: reopening the run in
// sumo-gui must not overwrite its results. A file option added to SumoArguments must be added
// to the lists in sumo_options.cc. Throws std::invalid_argument on an argument that is not a
// "--name value" pair.
std::string SumoConfigXml(const std::vector<std::string>& arguments, const std::filesystem::path& run_dir,
                          double end);

}  // namespace overtake::sim
