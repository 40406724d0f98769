// The streamed files of one run (events.csv, solves.csv, trajectories.csv, dumped
// instances): one method per kind of row, so that the closed loop never formats a cell.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "control/controller.h"
#include "control/scene.h"
#include "formulation/instance.h"
#include "sim/events.h"
#include "io/atomic_file.h"
#include "io/csv.h"
#include "sim/safety_measures.h"

namespace overtake::sim {

class RunOutputs {
 public:
  // Opens the CSV files in `out`; instances go to `dump_dir` every `dump_every`-th solve ("" = none).
  RunOutputs(const std::filesystem::path& out, std::filesystem::path dump_dir, int dump_every, double road_length);

  void Attempt(const sim::Attempt& attempt, bool measured, const AttemptSafety& safety);
  // One controller decision of `cav` at `time` in `situation` (its paper instance and sight
  // distance), with the backend's name and, when sampled, the sight its pass needed.
  void Solve(double time, const control::VehicleState& cav, const std::string& backend,
             const control::Situation& situation, const control::Decision& decision,
             const std::optional<control::NeededSight>& sight_needed = std::nullopt);
  // Writes `instance`, problem `problem` of `cav` at `time`, every `dump_every`-th call, as
  // <dump_dir>/t<time in ms, 8 digits>_<cav>_<problem>.json; nothing without a dump folder.
  void DumpInstance(double time, const std::string& cav, std::string_view problem, const formulation::Instance& instance);
  bool dumping() const { return !dump_dir_.empty(); }
  void Trajectories(double time, const control::Scene& scene);
  // Renames every CSV file into place (until then they are `*.tmp.<pid>`).
  void Commit();

 private:
  io::CsvFile events_, solves_, trajectories_;
  std::filesystem::path dump_dir_;
  int dump_every_;
  long dump_count_ = 0;
  double road_length_;
};

}  // namespace overtake::sim
