// The only part of the project that talks to SUMO (libsumo, in process): vehicles,
// positions, speeds, lanes, commands. Everything else works on sim::Scene.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "sim/demand.h"
#include "control/scene.h"
#include "sim/settings.h"

namespace overtake::sim {

struct SumoCollision {
  std::string collider, victim, type;
};

class SumoWorld {
 public:
  // Starts SUMO (libsumo is one simulation per process) on the network and additional file.
  SumoWorld(const std::filesystem::path& net, const std::filesystem::path& additional,
            const SimulationSettings& settings, const std::filesystem::path& log_dir);
  ~SumoWorld();
  SumoWorld(const SumoWorld&) = delete;
  SumoWorld& operator=(const SumoWorld&) = delete;

  void Insert(const Insertion& in);
  void Step();
  double Time() const;
  // Every vehicle on the road: x from the front bumper's position, `opposite` from the lane
  // id (a vehicle of AB on lane BA_0 drives in the opposite lane; getLaneIndex cannot tell).
  control::Scene ReadScene() const;
  // Vehicles that departed / arrived in the last step (arrived ones with their direction).
  std::vector<std::string> Departed() const;
  std::vector<std::pair<std::string, int>> Arrived();
  int StartingTeleports() const;
  std::vector<SumoCollision> Collisions() const;
  int Pending() const;

  // CAV commands. TakeControl: speed mode 0 (no safe-speed, acceleration or deceleration
  // override) and lane-change mode 0 (no autonomous changes, no safety check on commanded
  // ones): a collision, if any, is the controller's.
  void TakeControl(const std::string& id);
  void SetSpeed(const std::string& id, double v);
  // To the oncoming lane: changeLaneRelative(+1, d) (SUMO checks d * vmax fits in the road
  // left); back: changeLaneRelative(-1, 0) (a duration > 0 makes it flip, SUMO_NOTES.md).
  void ChangeToOpposite(const std::string& id, double duration);
  void ChangeToOwn(const std::string& id);
  // A CAV in the oncoming lane that stays there: changeLaneRelative(+1, duration) again. With
  // this TraCI request active, SUMO returns from MSLaneChanger::changeOpposite at once ("stay on
  // the opposite side") instead of evaluating LC2013's opposite overtaking for it, whose
  // arithmetic gives NaN in some states (maximumSafeStopSpeedEuler assertion, SIGABRT).
  // Lane-change mode 0 discards that evaluation's result anyway.
  void HoldOpposite(const std::string& id, double duration);

  bool IsCav(const std::string& id) const;

 private:
  struct Info {
    bool cav = false;
    int dir = 0;
    double length = 5.0;
  };
  SimulationSettings settings_;
  std::map<std::string, Info> info_;
  bool open_ = false;
};

}  // namespace overtake::sim
