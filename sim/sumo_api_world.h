// SumoWorld over the TraCI API, written once for both of SUMO's C++ bindings: libsumo (SUMO
// in this process) and libtraci (a SUMO or sumo-gui process over a socket) have the same
// classes and functions, in namespaces libsumo and libtraci. The two bindings' headers cannot
// both be included in one translation unit (libtraci.h defines LIBTRACI and then reuses
// libsumo's headers), so this template is instantiated in two files: sim/libsumo_world.cc with
// `Api` naming libsumo's classes, sim/traci_world.cc with libtraci's. Include it after
// <libsumo/libsumo.h> or <libsumo/libtraci.h>.
#pragma once

#ifndef LIBSUMO_NAMESPACE
#error "include <libsumo/libsumo.h> or <libsumo/libtraci.h> before sim/sumo_api_world.h"
#endif

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "sim/network.h"
#include "sim/sumo_ssm.h"
#include "sim/sumo_world.h"
#include "sim/vehicle_types.h"

namespace overtake::sim {

// `Api` has the member types Simulation, Vehicle and VehicleType of one binding.
template <class Api>
class SumoApiWorld : public SumoWorld {
 public:
  // The simulation was started (libsumo::Simulation::load, libtraci::Simulation::init) and is
  // closed by the destructor.
  explicit SumoApiWorld(const SimulationSettings& s) : settings_(s) {
    // sim.sumo_ssm: SUMO's SSM device on the CAV vType (1.15 cannot add it to a vehicle later).
    if (s.run.sumo_ssm) Api::VehicleType::setParameter(kCavType, kSsmDeviceParam, "true");
  }
  ~SumoApiWorld() override { Close(); }
  SumoApiWorld(const SumoApiWorld&) = delete;
  SumoApiWorld& operator=(const SumoApiWorld&) = delete;

  void Insert(const Insertion& in) override {
    const std::string route = in.dir == control::kForward ? kRouteForward : kRouteBackward;
    const std::string type = in.cav ? kCavType : kHdvType;
    const std::string pos = in.pos >= 0 ? std::to_string(in.pos) : "base";
    const std::string speed = in.speed >= 0 ? std::to_string(in.speed) : "max";
    Api::Vehicle::add(in.id, route, type, "now", "first", pos, speed);
    if (!in.cav) {
      Api::Vehicle::setMaxSpeed(in.id, in.desired_speed);
      Api::Vehicle::setParameter(in.id, "laneChangeModel.lcOpposite",
                                 settings_.traffic.hdv_opposite_overtaking ? "1" : "0");
    } else if (control::IsMpcMode(settings_.cav.mode)) {
      Api::Vehicle::setLaneChangeMode(in.id, 0);
    } else {
      // Baselines: SUMO drives the CAV; only sumo-lc2013 may use the opposite lane.
      Api::Vehicle::setParameter(in.id, "laneChangeModel.lcOpposite",
                                 settings_.cav.mode == control::Mode::kSumoLc2013 ? "1" : "0");
    }
    info_[in.id] = {in.cav, in.dir, in.cav ? settings_.cav.length : 5.0};
  }

  void Step() override { Api::Simulation::step(); }
  double Time() const override { return Api::Simulation::getTime(); }

  control::Scene ReadScene() const override {
    control::Scene scene;
    for (const std::string& id : Api::Vehicle::getIDList()) {
      auto it = info_.find(id);
      if (it == info_.end()) continue;
      control::VehicleState v;
      v.id = id;
      v.cav = it->second.cav;
      v.dir = it->second.dir;
      v.length = it->second.length;
      v.x = Api::Vehicle::getPosition(id).x;
      v.speed = Api::Vehicle::getSpeed(id);
      const std::string lane = Api::Vehicle::getLaneID(id);
      const std::string own = v.dir == control::kForward ? kEdgeForward : kEdgeBackward;
      v.opposite = lane.rfind(own + "_", 0) != 0 && lane.rfind(":", 0) != 0;
      scene.push_back(std::move(v));
    }
    return scene;
  }

  std::vector<std::string> Departed() const override { return Api::Simulation::getDepartedIDList(); }

  std::vector<std::pair<std::string, int>> Arrived() override {
    std::vector<std::pair<std::string, int>> out;
    for (const std::string& id : Api::Simulation::getArrivedIDList()) {
      auto it = info_.find(id);
      if (it == info_.end()) continue;
      out.emplace_back(id, it->second.dir);
      info_.erase(it);
    }
    return out;
  }

  int StartingTeleports() const override { return Api::Simulation::getStartingTeleportNumber(); }

  std::vector<SumoCollision> Collisions() const override {
    std::vector<SumoCollision> out;
    for (const libsumo::TraCICollision& c : Api::Simulation::getCollisions())
      out.push_back({c.collider, c.victim, c.type});
    return out;
  }

  int Pending() const override { return static_cast<int>(Api::Simulation::getPendingVehicles().size()); }

  void TakeControl(const std::string& id) override {
    Api::Vehicle::setSpeedMode(id, 0);
    Api::Vehicle::setLaneChangeMode(id, 0);
  }
  void SetSpeed(const std::string& id, double v) override { Api::Vehicle::setSpeed(id, std::max(0.0, v)); }
  void ChangeToOpposite(const std::string& id, double duration) override {
    Api::Vehicle::changeLaneRelative(id, 1, duration);
  }
  void ChangeToOwn(const std::string& id) override { Api::Vehicle::changeLaneRelative(id, -1, 0.0); }
  void HoldOpposite(const std::string& id, double duration) override {
    Api::Vehicle::changeLaneRelative(id, 1, duration);
  }

  void Remove(const std::string& id) override { Api::Vehicle::remove(id); }

  bool IsCav(const std::string& id) const override {
    auto it = info_.find(id);
    return it != info_.end() && it->second.cav;
  }

 protected:
  // Ends the simulation once (SUMO writes and closes its output files).
  void Close() {
    if (!open_) return;
    open_ = false;
    try {
      Api::Simulation::close();
    } catch (...) {
    }
  }

 private:
  struct Info {
    bool cav = false;
    int dir = 0;
    double length = 5.0;
  };
  SimulationSettings settings_;
  std::map<std::string, Info> info_;
  bool open_ = true;
};

}  // namespace overtake::sim
