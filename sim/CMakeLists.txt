# The simulation layer. overtake_sim_core: everything testable without SUMO (sensing,
# tracks, V2V, prediction, selection, instance building, controller, events, metrics).
# overtake_sim: the libsumo side (network, vehicle types, world, run loop).
overtake_add_library(overtake_sim_core overtake::sim_core
  SOURCES settings.cc sensing.cc tracks.cc v2v.cc prediction.cc selection.cc instance_builder.cc
          controller.cc events.cc collisions.cc metrics.cc perception.cc demand.cc vehicle_types.cc
  DEPS overtake::formulation overtake::solvers_api overtake::config nlohmann_json::nlohmann_json)

find_library(SUMOCPP_LIBRARY NAMES sumocpp REQUIRED)
find_path(SUMO_INCLUDE_DIR NAMES libsumo/libsumo.h REQUIRED)

overtake_add_library(overtake_sim overtake::sim
  SOURCES network.cc sumo_world.cc run.cc
  DEPS overtake::sim_core overtake::solver_config overtake::io
  PRIVATE_DEPS ${SUMOCPP_LIBRARY})
target_include_directories(overtake_sim PRIVATE ${SUMO_INCLUDE_DIR})

# `overtake simulate`, linked into the overtake binary by cli/CMakeLists.txt.
overtake_add_library(overtake_sim_cli overtake::sim_cli
  SOURCES ${PROJECT_SOURCE_DIR}/cli/simulate_command.cc
  DEPS overtake::sim CLI11::CLI11)
