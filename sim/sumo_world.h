// The only part of the project that talks to SUMO: vehicles, positions, speeds, lanes,
// commands. Everything else works on control::Scene. An interface, implemented once over the
// TraCI API (sim/sumo_api_world.h) for SUMO in this process (libsumo).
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

  virtual bool IsCav(const std::string& id) const = 0;
};

// SUMO in this process through libsumo (libsumo is one simulation per process), started with
// `arguments` (sim/sumo_options.h). Throws libsumo's exception when SUMO cannot load them.
std::unique_ptr<SumoWorld> OpenLibsumoWorld(const std::vector<std::string>& arguments,
                                            const SimulationSettings& settings);

}  // namespace overtake::sim
