// SumoWorld with SUMO in this process: the template of sim/sumo_api_world.h over libsumo.
#include <libsumo/libsumo.h>

#include "sim/sumo_api_world.h"

namespace overtake::sim {
namespace {

struct LibsumoApi {
  using Simulation = libsumo::Simulation;
  using Vehicle = libsumo::Vehicle;
  using VehicleType = libsumo::VehicleType;
};

}  // namespace

std::unique_ptr<SumoWorld> OpenLibsumoWorld(const std::vector<std::string>& arguments,
                                            const SimulationSettings& settings) {
  libsumo::Simulation::load(arguments);
  return std::make_unique<SumoApiWorld<LibsumoApi>>(settings);
}

}  // namespace overtake::sim
