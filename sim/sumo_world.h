// The only part of the project that talks to SUMO: vehicles, positions, speeds, lanes,
// commands. Everything else works on control::Scene. Two implementations of one interface,
// the same code over the same API (sim/sumo_api_world.h): SUMO in this process (libsumo),
// or a sumo-gui process driven over TraCI (libtraci) to watch a run.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "control/scene.h"
#include "sim/demand.h"
#include "sim/settings.h"

namespace overtake::sim {

struct SumoCollision {
  std::string collider, victim, type;
};

// What the GUI shows of a CAV's last decision, by its colour (sim/cav_colours.h).
enum class CavShown { kOwnLane, kOncomingLane, kFallback };

class SumoWorld {
 public:
  virtual ~SumoWorld() = default;

  virtual void Insert(const Insertion& in) = 0;
  virtual void Step() = 0;
  virtual double Time() const = 0;
  // Every vehicle on the road: x from the front bumper's position, `opposite` from the lane
  // id (a vehicle of AB on lane BA_0 drives in the opposite lane; getLaneIndex cannot tell).
  virtual control::Scene ReadScene() const = 0;
  // Vehicles that departed / arrived in the last step (arrived ones with their direction).
  virtual std::vector<std::string> Departed() const = 0;
  virtual std::vector<std::pair<std::string, int>> Arrived() = 0;
  virtual int StartingTeleports() const = 0;
  virtual std::vector<SumoCollision> Collisions() const = 0;
  virtual int Pending() const = 0;

  // CAV commands. TakeControl: speed mode 0 (no safe-speed, acceleration or deceleration
  // override) and lane-change mode 0 (no autonomous changes, no safety check on commanded
  // ones): a collision, if any, is the controller's.
  virtual void TakeControl(const std::string& id) = 0;
  virtual void SetSpeed(const std::string& id, double v) = 0;
  // To the oncoming lane: changeLaneRelative(+1, d) (SUMO checks d * vmax fits in the road
  // left); back: changeLaneRelative(-1, 0) (a duration > 0 makes it flip, SUMO_NOTES.md).
  virtual void ChangeToOpposite(const std::string& id, double duration) = 0;
  virtual void ChangeToOwn(const std::string& id) = 0;
  // A CAV in the oncoming lane that stays there: changeLaneRelative(+1, duration) again. With
  // this TraCI request active, SUMO returns from MSLaneChanger::changeOpposite at once ("stay on
  // the opposite side") instead of evaluating LC2013's opposite overtaking for it, whose
  // arithmetic gives NaN in some states (maximumSafeStopSpeedEuler assertion, SIGABRT).
  // Lane-change mode 0 discards that evaluation's result anyway.
  virtual void HoldOpposite(const std::string& id, double duration) = 0;
  // Takes a vehicle off the road at once (a fault: faults.vehicle_removal).
  virtual void Remove(const std::string& id) = 0;
  // Shows a CAV's state in the GUI; nothing without one (the simulation is the same).
  virtual void ShowCav(const std::string& /*id*/, CavShown /*state*/) {}

  virtual bool IsCav(const std::string& id) const = 0;
};

// `overtake simulate --gui`: how the sumo-gui window runs.
struct GuiOptions {
  bool on = false;                  // drive sumo-gui over TraCI instead of libsumo in process
  std::string binary = "sumo-gui";  // the GUI program (found on PATH)
  double delay_ms = 100.0;          // sumo-gui --delay: wall ms between steps (100: real time at 0.1 s steps)
  double screenshot_every = 0.0;    // simulated s between screenshots into RUN/gui/ (0: none)
};

// SUMO in this process through libsumo (libsumo is one simulation per process), started with
// `arguments` (sim/sumo_options.h). Throws libsumo's exception when SUMO cannot load them.
std::unique_ptr<SumoWorld> OpenLibsumoWorld(const std::vector<std::string>& arguments,
                                            const SimulationSettings& settings);
// A sumo-gui process started with `arguments` plus the GUI's own options, its output in
// `run_dir`/sumo-gui.log, driven through libtraci. Throws std::runtime_error when it does not
// come up, e.g. without an X display.
std::unique_ptr<SumoWorld> OpenGuiWorld(const std::vector<std::string>& arguments, const SimulationSettings& settings,
                                        const GuiOptions& gui, const std::filesystem::path& run_dir);

inline std::unique_ptr<SumoWorld> OpenSumoWorld(const std::vector<std::string>& arguments,
                                                const SimulationSettings& settings, const GuiOptions& gui,
                                                const std::filesystem::path& run_dir) {
  return gui.on ? OpenGuiWorld(arguments, settings, gui, run_dir) : OpenLibsumoWorld(arguments, settings);
}

}  // namespace overtake::sim
