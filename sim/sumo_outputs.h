// SUMO's own output files on request (`sim.sumo_outputs`): each named output is written by
// SUMO itself into the run folder, in SUMO's formats, so that sumo-tools' scripts
// (/usr/share/sumo/tools: plot_trajectories.py, sumolib.xml, ...) read a run as they read
// any SUMO simulation.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "config/choice.h"

namespace overtake::sim {

enum class SumoOutput { kFcd, kTripinfo, kCollision, kStatistic };

// The SUMO option that enables an output and the file it writes in the run folder.
struct SumoOutputFile {
  SumoOutput output;
  const char* option;  // e.g. "--fcd-output"
  const char* file;    // e.g. "sumo-fcd.xml"
};
inline constexpr std::array<SumoOutputFile, 4> kSumoOutputFiles{{
    {SumoOutput::kFcd, "--fcd-output", "sumo-fcd.xml"},
    {SumoOutput::kTripinfo, "--tripinfo-output", "sumo-tripinfo.xml"},
    {SumoOutput::kCollision, "--collision-output", "sumo-collisions.xml"},
    {SumoOutput::kStatistic, "--statistic-output", "sumo-statistics.xml"},
}};

// The file that `output` writes in the run folder, e.g. "sumo-fcd.xml".
std::string SumoOutputFileName(SumoOutput output);

// The SUMO options for `outputs`, each writing into `run_dir`: "--fcd-output", "DIR/sumo-fcd.xml", ...
std::vector<std::string> SumoOutputArguments(const std::vector<SumoOutput>& outputs,
                                             const std::filesystem::path& run_dir);

}  // namespace overtake::sim

namespace overtake::config {

template <>
struct ChoiceNames<sim::SumoOutput> {
  static constexpr std::array<ChoiceOption<sim::SumoOutput>, 4> options{{
      {sim::SumoOutput::kFcd, "fcd", "floating car data: every vehicle's position, speed, lane at every step (sumo-fcd.xml)"},
      {sim::SumoOutput::kTripinfo, "tripinfo", "one record per arrived vehicle: depart, arrival, duration, waiting (sumo-tripinfo.xml)"},
      {sim::SumoOutput::kCollision, "collision", "SUMO's collision records (sumo-collisions.xml)"},
      {sim::SumoOutput::kStatistic, "statistic", "SUMO's run statistics: vehicles, teleports, safety, trip means (sumo-statistics.xml)"},
  }};
};

}  // namespace overtake::config
