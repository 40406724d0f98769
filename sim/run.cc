#include "sim/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "formulation/instance_io.h"
#include "io/atomic_file.h"
#include "io/csv.h"
#include "sim/collisions.h"
#include "sim/controller.h"
#include "sim/demand.h"
#include "sim/events.h"
#include "sim/instance_builder.h"
#include "sim/metrics.h"
#include "sim/network.h"
#include "sim/perception.h"
#include "sim/selection.h"
#include "sim/settings.h"
#include "sim/sumo_world.h"
#include "sim/vehicle_types.h"
#include "solvers/backend_from_config.h"

namespace overtake::sim {
namespace {

// Speed command of one CAV over one controller period: the trapezoid model of the MPC,
// v(t) = v0 + (u1 - v0) (t - t_k) / Ts, applied at each SUMO step of the period.
struct Ramp {
  double v0 = 0, u1 = 0;
  int step = 0, steps = 1;
  double Next() {
    step = std::min(step + 1, steps);
    return v0 + (u1 - v0) * step / steps;
  }
};

std::string DirName(int dir) { return dir == kForward ? "ab" : "ba"; }

}  // namespace

RunSummary RunSimulation(config::Config& config, const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  SimulationSettings settings = SettingsFromConfig(config);
  std::unique_ptr<solvers::Backend> backend = solvers::BackendFromConfig(config);
  config.RequireAllKnown();
  const std::string backend_name(backend->name());

  const std::filesystem::path out = options.out;
  std::filesystem::create_directories(out);
  if (!options.dump_instances.empty()) std::filesystem::create_directories(options.dump_instances);
  io::AtomicWriteFile(out / "config.toml", config.ResolvedToml());
  const std::filesystem::path net_dir = out / "network";
  const std::filesystem::path net = BuildNetwork(settings.road, net_dir);
  io::AtomicWriteFile(net_dir / "vehicles.add.xml", VehicleTypesXml(settings));

  io::CsvFile events_csv(out / "events.csv", {"cav", "direction", "start_s", "end_s", "duration_s", "start_pos_m",
                                              "end_pos_m", "outcome", "success", "ahead_at_start", "passed",
                                              "min_gap_oncoming_m", "measured"});
  io::CsvFile solves_csv(out / "solves.csv", {"time_s", "vehicle", "backend", "status", "ms", "nodes", "objective",
                                              "fallback", "fallback_status", "fallback_ms", "lane", "target_lane",
                                              "speed", "target_speed", "vehicles"});
  io::CsvFile traj_csv(out / "trajectories.csv", {"time_s", "vehicle", "type", "direction", "position_m", "lane",
                                                  "speed_mps"});

  const ControlSettings& ctl = settings.control;
  const int period_steps = static_cast<int>(std::lround(ctl.period / settings.run.step));
  const long total_steps = std::lround(settings.run.duration / settings.run.step);
  const long traj_every =
      settings.run.trajectory_interval > 0 ? std::max(1L, std::lround(settings.run.trajectory_interval / settings.run.step)) : 0;
  const double L = settings.road.length;

  SumoWorld world(net, net_dir / "vehicles.add.xml", settings, out);
  Demand demand(settings.traffic, settings.run.step, settings.run.seed);
  Perception perception(settings, settings.run.seed ^ 0x9E3779B97F4A7C15ULL);
  Controller controller(std::move(backend), ctl);
  EventDetector events(L);
  CollisionLog collisions;
  Metrics metrics(settings.run.warmup, settings.run.duration, settings.run.step);
  std::map<std::string, Ramp> ramps;
  std::set<std::string> controlled;
  long solve_count = 0;
  // CAVs that commanded a change into the oncoming lane last period; a CAV still in its own
  // lane at its next decision had the change refused by SUMO (counted, not corrected).
  std::set<std::string> pending_out;
  long lane_changes_refused = 0;

  auto write_events = [&](const std::vector<Attempt>& closed) {
    for (const Attempt& a : closed)
      events_csv.Row({a.cav, DirName(a.dir), io::CsvNumber(a.start), io::CsvNumber(a.end),
                      io::CsvNumber(a.end - a.start), io::CsvNumber(a.start_s), io::CsvNumber(a.end_s), a.outcome,
                      a.success ? "1" : "0", std::to_string(a.ahead_at_start.size()), std::to_string(a.passed),
                      io::CsvNumber(a.min_gap_oncoming), metrics.Measuring(a.start) ? "1" : "0"});
  };

  for (const Insertion& in : ParseScenario(settings.traffic.scenario)) world.Insert(in);

  Scene scene = world.ReadScene();
  Scene previous;
  auto last_progress = wall_start;
  for (long k = 0; k < total_steps; ++k) {
    const double t = k * settings.run.step;
    if (k % period_steps == 0) {
      perception.Sense(t, scene);
      std::map<std::string, bool> intents;  // CAVs that commanded a lane change this period
      for (int index : DecisionOrder(scene, L)) {
        const VehicleState& cav = scene[index];
        const Frame frame{cav.dir, L};
        std::vector<Track> known = perception.Known(cav, t);
        ApplyIntents(known, intents);
        const std::vector<Selected> selected = SelectVehicles(frame, frame.S(cav.x), known);
        const formulation::Instance instance = BuildInstance(cav, frame, selected, settings);
        const Decision d = controller.Decide(cav.id, instance);
        const bool measured = metrics.Measuring(t);
        metrics.OnSolve(backend_name, d.solution.solve_time_ms, d.fallback_kind, measured);
        if (d.relaxed_solution) metrics.OnSolveTime(backend_name, d.relaxed_solution->solve_time_ms);
        solves_csv.Row({io::CsvNumber(t), cav.id, backend_name, std::string(solvers::ToString(d.solution.status)),
                        io::CsvNumber(d.solution.solve_time_ms), std::to_string(d.solution.nodes),
                        io::CsvNumber(d.solution.objective),
                        std::to_string(d.fallback_kind),
                        d.relaxed_solution ? std::string(solvers::ToString(d.relaxed_solution->status)) : "",
                        d.relaxed_solution ? io::CsvNumber(d.relaxed_solution->solve_time_ms) : "",
                        std::to_string(instance.ego.lane), std::to_string(d.target_lane),
                        io::CsvNumber(cav.speed), io::CsvNumber(d.target_speed),
                        std::to_string(instance.vehicles.size())});
        if (!options.dump_instances.empty() && solve_count % options.dump_every == 0) {
          std::ostringstream name;
          name << "t" << std::setw(7) << std::setfill('0') << std::lround(t * 10) << "_" << cav.id << ".json";
          io::AtomicWriteFile(options.dump_instances / name.str(), formulation::SerializeInstance(instance) + "\n");
        }
        ++solve_count;
        if (controlled.insert(cav.id).second) world.TakeControl(cav.id);
        const int lane = frame.Lane(cav);
        if (pending_out.erase(cav.id) && lane == formulation::kOwnLane) ++lane_changes_refused;
        if (d.target_lane != lane) {
          intents[cav.id] = !cav.opposite;
          if (d.target_lane == formulation::kOncomingLane) {
            // SUMO drops the change unless duration * vmax fits in the road left.
            const double left = std::max(0.0, L - frame.S(cav.x));
            world.ChangeToOpposite(cav.id, std::clamp(0.5 * left / ctl.limits.v_max, 0.1, ctl.period));
            pending_out.insert(cav.id);
          } else {
            world.ChangeToOwn(cav.id);
          }
        } else if (lane == formulation::kOncomingLane) {
          // Staying in the oncoming lane: an explicit request to stay until the next decision,
          // so that SUMO does not run its own opposite-overtaking evaluation on the CAV (in
          // SUMO 1.15 it can produce NaN and abort; docs/decisions/sim.md, "Holding the oncoming lane").
          world.HoldOpposite(cav.id, ctl.period + settings.run.step);
        }
        ramps[cav.id] = Ramp{cav.speed, d.target_speed, 0, period_steps};
      }
    }
    for (auto& [id, ramp] : ramps) world.SetSpeed(id, ramp.Next());
    for (const Insertion& in : demand.Step()) world.Insert(in);

    world.Step();
    const double now = (k + 1) * settings.run.step;
    previous = std::move(scene);
    scene = world.ReadScene();

    for (const SumoCollision& c : world.Collisions()) {
      Collision col;
      col.time = now;
      col.a = std::min(c.collider, c.victim);
      col.b = std::max(c.collider, c.victim);
      col.a_cav = world.IsCav(col.a) || col.a.rfind("cav.", 0) == 0;
      col.b_cav = world.IsCav(col.b) || col.b.rfind("cav.", 0) == 0;
      col.source = "sumo";
      col.type = c.type;
      collisions.Add(col);
    }
    for (Collision& c : GeometricCollisions(now, previous, scene)) collisions.Add(std::move(c));
    metrics.OnTeleports(world.StartingTeleports());
    std::set<std::string> on_road;
    for (const VehicleState& v : scene) on_road.insert(v.id);
    for (const auto& [id, dir] : world.Arrived()) metrics.OnArrived(now, dir);
    for (auto it = ramps.begin(); it != ramps.end();) {
      if (!on_road.count(it->first)) {
        controller.Forget(it->first);
        perception.Forget(it->first);
        it = ramps.erase(it);
      } else {
        ++it;
      }
    }
    events.Update(now, scene);
    write_events(events.TakeClosed());
    metrics.OnStep(now, scene);
    if (traj_every > 0 && (k + 1) % traj_every == 0) {
      for (const VehicleState& v : scene)
        traj_csv.Row({io::CsvNumber(now), v.id, v.cav ? "cav" : "hdv", DirName(v.dir),
                      io::CsvNumber(Frame{v.dir, L}.S(v.x)), v.opposite ? "1" : "0", io::CsvNumber(v.speed)});
    }
    if (options.progress && settings.run.progress_interval > 0) {
      const auto wall_now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(wall_now - last_progress).count() >= settings.run.progress_interval ||
          k + 1 == total_steps) {
        last_progress = wall_now;
        const double wall = std::chrono::duration<double>(wall_now - wall_start).count();
        std::cerr << "\rsimulate: t = " << std::fixed << std::setprecision(1) << now << " / "
                  << settings.run.duration << " s, real-time factor " << std::setprecision(2)
                  << (wall > 0 ? now / wall : 0.0) << "x, vehicles " << scene.size() << ", attempts "
                  << events.attempts().size() << ", collisions " << collisions.all().size() << std::flush;
        if (k + 1 == total_steps) std::cerr << "\n";
      }
    }
  }
  events.Finish(settings.run.duration);
  write_events(events.TakeClosed());

  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  RunSummary summary;
  summary.wall_s = wall_s;
  summary.simulated_s = settings.run.duration;
  nlohmann::json m = metrics.MetricsJson(events.attempts(), collisions);
  m["mode"] = settings.cav.mode;
  m["backend"] = backend_name;
  m["seed"] = settings.run.seed;
  m["lane_changes_refused"] = lane_changes_refused;
  m["format"] = "overtake-metrics/1";
  nlohmann::json col = nlohmann::json::array();
  for (const Collision& c : collisions.all())
    col.push_back({{"time_s", c.time}, {"a", c.a}, {"b", c.b}, {"involved", c.Involved()}, {"source", c.source},
                   {"type", c.type}});
  m["collisions"] = col;
  summary.metrics_json = m.dump(2) + "\n";
  events_csv.Commit();
  solves_csv.Commit();
  traj_csv.Commit();
  io::AtomicWriteFile(out / "timing.json", metrics.TimingJson(wall_s, settings.run.duration).dump(2) + "\n");
  io::AtomicWriteFile(out / "metrics.json", summary.metrics_json);
  return summary;
}

}  // namespace overtake::sim
