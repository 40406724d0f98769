#include "sim/run.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iterator>
#include <string>
#include <iostream>

#include <nlohmann/json.hpp>

#include "sim/choices.h"
#include "sim/closed_loop.h"
#include "sim/gui_settings.h"
#include "sim/network.h"
#include "io/atomic_file.h"
#include "io/csv.h"
#include "io/number_text.h"
#include "io/output_folder.h"
#include "sim/attempt_outcomes.h"
#include "sim/run_folder.h"
#include "sim/run_outputs.h"
#include "sim/safety_measures.h"
#include "sim/sumo_options.h"
#include "sim/sumo_ssm.h"
#include "sim/settings.h"
#include "sim/sumo_world.h"
#include "sim/vehicle_types.h"
#include "solvers/backend_from_config.h"

namespace overtake::sim {
namespace {

nlohmann::json CollisionsJson(const CollisionLog& log) {
  nlohmann::json out = nlohmann::json::array();
  for (const Collision& c : log.all())
    out.push_back({{"time_s", c.time}, {"a", c.a}, {"b", c.b}, {"involved", c.Involved()}, {"source", c.source},
                   {"type", c.type}});
  return out;
}

// The one rule for the solve budget of a period: the controller's control.time_limit_ms and
// the backend's own solver.<backend>.time_limit_ms both apply, so the smaller wins. Stated
// at the top of the resolved config.toml (and on stderr), with both values.
std::string TimeBudgetNote(const config::Config& config, const SimulationSettings& settings,
                           const std::string& backend) {
  const std::string key = "solver." + backend + ".time_limit_ms";
  const std::string backend_limit = config.Resolved(key).value_or("none");
  double effective = settings.control.time_limit_ms;
  try {
    effective = std::min(effective, std::stod(backend_limit));
  } catch (const std::exception&) {
  }
  return "# solve time limit per period: the smaller of control.time_limit_ms = " +
         io::NumberText(settings.control.time_limit_ms) + " and " + key + " = " + backend_limit + ", i.e. " + io::NumberText(effective) +
         " ms\n";
}

// metrics.json of a finished loop: the run's metrics, its safety measures and attempt outcomes.
nlohmann::json RunMetricsJson(const ClosedLoop& loop, const SimulationSettings& settings) {
  nlohmann::json m = loop.metrics().MetricsJson(loop.events().attempts(), loop.collisions());
  m["format"] = kMetricsFormat;
  m["mode"] = std::string(config::ToString(settings.cav.mode));
  m["profile"] = std::string(config::ToString(settings.control.profile));
  m["backend"] = loop.backend_name();
  m["seed"] = settings.run.seed;
  m["lane_changes_refused"] = loop.lane_changes_refused();
  m["faults"] = loop.FaultsJson();
  m["collisions"] = CollisionsJson(loop.collisions());
  m.update(loop.safety().Json());
  m.update(AttemptOutcomesJson(SummarizeAttempts(loop.events().attempts(), settings.run.warmup)));
  return m;
}

// sim.sumo_ssm: SUMO's own measures of the same things, read after SUMO closed its files.
void AddSumoCrossCheck(const std::filesystem::path& out, const SimulationSettings& settings, nlohmann::json& m) {
  const SafetySettings safety;
  m.update(SsmJson(SummarizeSsm(ReadSsmFile(out / kSsmFileName).value_or(std::vector<SsmEncounter>{}),
                                safety.ttc_threshold, settings.run.warmup)));
  std::ifstream log(out / "sumo-errors.log");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  m["sumo_hdv_emergency_brakes"] = CountEmergencyBrakeEpisodes(
      ParseEmergencyBraking(text), [](const std::string& id) { return id.rfind("hdv.", 0) == 0; },
      settings.run.warmup);
}

// Refuses (io::OutputFolderError) a run or dump folder with files a run does not write, before
// anything is touched; then clears an earlier run's files there, temporaries of a killed run
// included, so that this run starts from scratch.
void PrepareRunFolders(const std::filesystem::path& out, const std::string& dump_instances) {
  const std::filesystem::path dump = dump_instances;
  const auto run_entry = [&](const std::string& name) {
    // A dump folder inside the run folder is the dump folder's own business.
    if (!dump.empty() && (out / name).lexically_normal() == dump.lexically_normal()) return io::EntryKind::kKept;
    return ClassifyRunFolderEntry(name);
  };
  io::CheckOutputFolder(out, run_entry, "overtake simulate");
  if (!dump.empty()) io::CheckOutputFolder(dump, ClassifyDumpFolderEntry, "overtake simulate --dump-instances");
  io::ClearOwnedEntries(out, run_entry);
  if (!dump.empty()) io::ClearOwnedEntries(dump, ClassifyDumpFolderEntry);
}

}  // namespace

RunSummary RunSimulation(config::Config& config, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const SimulationSettings settings = SettingsFromConfig(config);
  std::unique_ptr<solvers::Backend> backend = solvers::BackendFromConfig(config);
  config.RequireAllKnown();

  const std::filesystem::path out = options.out;
  PrepareRunFolders(out, options.dump_instances);
  std::filesystem::create_directories(out);
  const std::string budget = TimeBudgetNote(config, settings, std::string(backend->name()));
  if (options.progress) std::cerr << "simulate: " << budget.substr(2);
  io::AtomicWriteFile(out / "config.toml", budget + config.ResolvedToml());
  const std::filesystem::path net_dir = out / "network";
  const std::filesystem::path net = BuildNetwork(settings.road, net_dir);
  io::AtomicWriteFile(net_dir / "vehicles.add.xml", VehicleTypesXml(settings));

  const std::vector<std::string> sumo_args = SumoArguments(settings, net, net_dir / "vehicles.add.xml", out);
  io::AtomicWriteFile(out / kSumoConfigFileName, SumoConfigXml(sumo_args, out, settings.run.duration));

  RunOutputs outputs(out, options.dump_instances, options.dump_every, settings.road.length);
  nlohmann::json m;
  nlohmann::json timing;
  {
    std::unique_ptr<SumoWorld> world = OpenSumoWorld(sumo_args, settings, options.gui, out);
    ClosedLoop loop(settings, std::move(backend), *world, outputs, options.progress);
    try {
      loop.Run();
    } catch (const std::exception& e) {
      // In a --gui run a failing TraCI call most often means that the window was closed.
      if (!options.gui.on) throw;
      throw std::runtime_error(std::string("--gui: the run stopped: ") + e.what() +
                               " (was the sumo-gui window closed? its output: " + (out / kGuiLogFileName).string() + ")");
    }
    m = RunMetricsJson(loop, settings);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    timing = loop.metrics().TimingJson(wall_s, settings.run.duration);
    if (options.gui.on) timing["gui"] = true;  // wall time and real-time factor include drawing
  }  // SUMO is closed here: its own output files are complete.
  if (settings.run.sumo_ssm) AddSumoCrossCheck(out, settings, m);

  RunSummary summary;
  summary.wall_s = timing["wall_s"];
  summary.simulated_s = settings.run.duration;
  summary.metrics_json = m.dump(2) + "\n";
  outputs.Commit();
  io::AtomicWriteFile(out / "timing.json", timing.dump(2) + "\n");
  io::AtomicWriteFile(out / "metrics.json", summary.metrics_json);
  return summary;
}

}  // namespace overtake::sim
