// The closed loop of one run, step by step as in the paper: every controller period Ts each
// CAV senses, shares (V2V), predicts and selects, decides (MI-MPC) and actuates; every SUMO
// step the loop records what happened (collisions, attempts, metrics, trajectories).
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "control/controller.h"
#include "control/perception.h"
#include "control/scene.h"
#include "sim/collisions.h"
#include "sim/demand.h"
#include "sim/events.h"
#include "sim/fault_injection.h"
#include "sim/faulty_backend.h"
#include "sim/metrics.h"
#include "sim/run_outputs.h"
#include "sim/safety_measures.h"
#include "sim/settings.h"
#include "sim/sumo_world.h"

namespace overtake::sim {

// Speed command of one CAV over one controller period: the trapezoid model of the MPC,
// v(t) = v0 + (u1 - v0) (t - t_k) / Ts, applied at each SUMO step of the period.
struct SpeedRamp {
  double v0 = 0, u1 = 0;
  int step = 0, steps = 1;
  double Next() {
    step = std::min(step + 1, steps);
    return v0 + (u1 - v0) * step / steps;
  }
};

class ClosedLoop {
 public:
  ClosedLoop(const SimulationSettings& settings, std::unique_ptr<solvers::Backend> backend, SumoWorld& world,
             RunOutputs& outputs, bool progress);

  // Runs sim.duration seconds; afterwards the attempts, collisions and metrics are final.
  void Run();

  const EventDetector& events() const { return events_; }
  const CollisionLog& collisions() const { return collisions_; }
  const Metrics& metrics() const { return metrics_; }
  const SafetyMonitor& safety() const { return safety_; }
  long lane_changes_refused() const { return lane_changes_refused_; }
  // The injected faults ([faults]) and the V2V links' deliveries and losses, as metrics.json's "faults".
  nlohmann::json FaultsJson() const;
  const std::string& backend_name() const { return backend_name_; }

 private:
  // Every Ts: sense and share, then each CAV in DecisionOrder predicts, decides, actuates.
  void ControlPeriod(double time);
  // The MI-MPC instance of `cav`: its known tracks (with this period's lane-change intents
  // of the CAVs that decided before it), the selected vehicles and their predictions.
  control::Situation Predict(const control::VehicleState& cav, double time);
  // sim.sight_needed_every: the sight the pass of `situation` needs, at every N-th measured
  // decision behind a slower leader with a pass problem; nullopt when not sampled. Off under solver faults (the extra solves would draw them).
  std::optional<control::NeededSight> SampleNeededSight(const control::Situation& situation,
                                                       const control::Decision& decision, bool measured);
  // Speed ramp and lane command of one decision; counts lane changes SUMO refused.
  void Actuate(const control::VehicleState& cav, const control::Decision& decision);
  // faults.vehicle_removal: after the period's decisions, a vehicle near a CAV vanishes.
  void RemoveVehicle();
  // Every SUMO step: ramps, demand, SUMO, then Record.
  void Step(long k);
  // Collisions (SUMO's and geometric), teleports, arrivals, safety measures, attempts,
  // metrics, trajectories.
  void Record(long k, double now);
  // The attempts closed since the last call, with their safety measures, to events.csv.
  void WriteClosedAttempts();
  void ReportProgress(long k, double now);

  SimulationSettings settings_;
  FaultInjector faults_;
  FaultyBackend* faulty_ = nullptr;  // the controller's backend when [faults] injects solver faults
  std::string backend_name_;
  SumoWorld& world_;
  RunOutputs& outputs_;
  bool progress_;
  int period_steps_;
  long total_steps_;
  long trajectory_every_;

  Demand demand_;
  control::Perception perception_;
  control::Controller controller_;
  EventDetector events_;
  CollisionLog collisions_;
  Metrics metrics_;
  SafetyMonitor safety_;

  control::Scene scene_, previous_;
  std::map<std::string, SpeedRamp> ramps_;
  std::set<std::string> controlled_;
  // CAVs that commanded a lane change in this period: known in their new lane to the CAVs
  // deciding after them (control/perception.h, ApplyIntents).
  std::map<std::string, bool> intents_;
  // CAVs that commanded a change into the oncoming lane last period; one still in its own
  // lane at its next decision had the change refused by SUMO (counted, not corrected).
  std::set<std::string> pending_out_;
  long lane_changes_refused_ = 0;
  long pass_questions_ = 0;  // measured decisions behind a slower leader with a pass problem (SampleNeededSight)
  double period_time_ = 0.0;  // the time of the current control period (names dumped instances)
  std::chrono::steady_clock::time_point wall_start_, last_progress_;
};

}  // namespace overtake::sim
