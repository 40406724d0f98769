# The simulation layer, the SUMO side of the closed loop. overtake_sim_core: the parts testable
# without SUMO (settings from configs, demand, vehicle types, events, collisions, metrics,
# outputs, the SUMO options and run.sumocfg). overtake_sim: the SUMO side (network, the world over libsumo,
# the closed loop).
overtake_add_library(overtake_sim_core overtake::sim_core
  SOURCES settings.cc events.cc collisions.cc metrics.cc run_outputs.cc demand.cc vehicle_types.cc
          safety_measures.cc attempt_outcomes.cc sumo_ssm.cc sumo_outputs.cc sumo_options.cc
  DEPS overtake::control overtake::config overtake::io nlohmann_json::nlohmann_json)

find_library(SUMOCPP_LIBRARY NAMES sumocpp REQUIRED)
find_path(SUMO_INCLUDE_DIR NAMES libsumo/libsumo.h REQUIRED)

overtake_add_library(overtake_sim overtake::sim
  SOURCES network.cc libsumo_world.cc closed_loop.cc run.cc
  DEPS overtake::sim_core overtake::solver_config overtake::io
  PRIVATE_DEPS ${SUMOCPP_LIBRARY})
target_include_directories(overtake_sim PRIVATE ${SUMO_INCLUDE_DIR})

# `overtake simulate`, linked into the overtake binary by cli/CMakeLists.txt.
overtake_add_library(overtake_sim_cli overtake::sim_cli
  SOURCES ${PROJECT_SOURCE_DIR}/cli/simulate_command.cc
  DEPS overtake::sim CLI11::CLI11)
