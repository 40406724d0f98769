#include "sim/sumo_world.h"

#include <libsumo/libsumo.h>

#include <algorithm>

#include "sim/network.h"
#include "sim/sumo_ssm.h"
#include "sim/vehicle_types.h"

namespace overtake::sim {

SumoWorld::SumoWorld(const std::filesystem::path& net, const std::filesystem::path& additional,
                     const SimulationSettings& s, const std::filesystem::path& log_dir)
    : settings_(s) {
  std::vector<std::string> args = {
      "-n", net.string(), "-a", additional.string(),
      "--step-length", std::to_string(s.run.step),
      "--seed", std::to_string(s.run.seed % 2147483647ULL),
      "--collision.action", s.run.collision_action,
      "--collision.mingap-factor", "0",
      "--collision.check-junctions", "true",
      "--time-to-teleport", std::to_string(s.run.time_to_teleport > 0 ? s.run.time_to_teleport : -1),
      "--lanechange.duration", "0",
      "--no-step-log", "true",
      "--no-warnings", "true",
      "--duration-log.disable", "true",
      "--error-log", (log_dir / "sumo-errors.log").string(),
      "--begin", "0",
  };
  // sim.sumo_ssm: SUMO's SSM device on the CAV vType (1.15 cannot add it to a vehicle later) and
  // emergency-braking warnings for HDV decelerations above 4.5 m/s², as cross-checks (sim/sumo_ssm.h).
  if (s.run.sumo_ssm) for (std::string& a : SumoCrossCheckArguments(log_dir)) args.push_back(std::move(a));
  libsumo::Simulation::load(args);
  if (s.run.sumo_ssm) libsumo::VehicleType::setParameter(kCavType, kSsmDeviceParam, "true");
  open_ = true;
}

SumoWorld::~SumoWorld() {
  if (open_) {
    try {
      libsumo::Simulation::close();
    } catch (...) {
    }
  }
}

void SumoWorld::Insert(const Insertion& in) {
  const std::string route = in.dir == control::kForward ? kRouteForward : kRouteBackward;
  const std::string type = in.cav ? kCavType : kHdvType;
  const std::string pos = in.pos >= 0 ? std::to_string(in.pos) : "base";
  const std::string speed = in.speed >= 0 ? std::to_string(in.speed) : "max";
  libsumo::Vehicle::add(in.id, route, type, "now", "first", pos, speed);
  if (!in.cav) {
    libsumo::Vehicle::setMaxSpeed(in.id, in.desired_speed);
    libsumo::Vehicle::setParameter(in.id, "laneChangeModel.lcOpposite",
                                   settings_.traffic.hdv_opposite_overtaking ? "1" : "0");
  } else if (control::IsMpcMode(settings_.cav.mode)) {
    libsumo::Vehicle::setLaneChangeMode(in.id, 0);
  } else {
    // Baselines: SUMO drives the CAV; only sumo-lc2013 may use the opposite lane.
    libsumo::Vehicle::setParameter(in.id, "laneChangeModel.lcOpposite",
                                   settings_.cav.mode == control::Mode::kSumoLc2013 ? "1" : "0");
  }
  info_[in.id] = {in.cav, in.dir, in.cav ? settings_.cav.length : 5.0};
}

void SumoWorld::Step() { libsumo::Simulation::step(); }

double SumoWorld::Time() const { return libsumo::Simulation::getTime(); }

control::Scene SumoWorld::ReadScene() const {
  control::Scene scene;
  for (const std::string& id : libsumo::Vehicle::getIDList()) {
    auto it = info_.find(id);
    if (it == info_.end()) continue;
    control::VehicleState v;
    v.id = id;
    v.cav = it->second.cav;
    v.dir = it->second.dir;
    v.length = it->second.length;
    v.x = libsumo::Vehicle::getPosition(id).x;
    v.speed = libsumo::Vehicle::getSpeed(id);
    const std::string lane = libsumo::Vehicle::getLaneID(id);
    const std::string own = v.dir == control::kForward ? kEdgeForward : kEdgeBackward;
    v.opposite = lane.rfind(own + "_", 0) != 0 && lane.rfind(":", 0) != 0;
    scene.push_back(std::move(v));
  }
  return scene;
}

std::vector<std::string> SumoWorld::Departed() const { return libsumo::Simulation::getDepartedIDList(); }

std::vector<std::pair<std::string, int>> SumoWorld::Arrived() {
  std::vector<std::pair<std::string, int>> out;
  for (const std::string& id : libsumo::Simulation::getArrivedIDList()) {
    auto it = info_.find(id);
    if (it == info_.end()) continue;
    out.emplace_back(id, it->second.dir);
    info_.erase(it);
  }
  return out;
}

int SumoWorld::StartingTeleports() const { return libsumo::Simulation::getStartingTeleportNumber(); }

std::vector<SumoCollision> SumoWorld::Collisions() const {
  std::vector<SumoCollision> out;
  for (const libsumo::TraCICollision& c : libsumo::Simulation::getCollisions())
    out.push_back({c.collider, c.victim, c.type});
  return out;
}

int SumoWorld::Pending() const { return static_cast<int>(libsumo::Simulation::getPendingVehicles().size()); }

void SumoWorld::TakeControl(const std::string& id) {
  libsumo::Vehicle::setSpeedMode(id, 0);
  libsumo::Vehicle::setLaneChangeMode(id, 0);
}

void SumoWorld::SetSpeed(const std::string& id, double v) { libsumo::Vehicle::setSpeed(id, std::max(0.0, v)); }

void SumoWorld::ChangeToOpposite(const std::string& id, double duration) {
  libsumo::Vehicle::changeLaneRelative(id, 1, duration);
}

void SumoWorld::ChangeToOwn(const std::string& id) { libsumo::Vehicle::changeLaneRelative(id, -1, 0.0); }

void SumoWorld::HoldOpposite(const std::string& id, double duration) {
  libsumo::Vehicle::changeLaneRelative(id, 1, duration);
}

bool SumoWorld::IsCav(const std::string& id) const {
  auto it = info_.find(id);
  return it != info_.end() && it->second.cav;
}

}  // namespace overtake::sim
