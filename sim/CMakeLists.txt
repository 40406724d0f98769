# The simulation layer, the SUMO side of the closed loop. overtake_sim_core: the parts testable
# without SUMO (settings from configs, demand, vehicle types, events, collisions, metrics,
# outputs, the SUMO options and run.sumocfg, sumo-gui's options and view). overtake_sim: the
# SUMO side (network, the worlds over libsumo and libtraci, the sumo-gui process, the loop).
overtake_add_library(overtake_sim_core overtake::sim_core
  SOURCES settings.cc events.cc collisions.cc metrics.cc run_outputs.cc demand.cc vehicle_types.cc
          safety_measures.cc attempt_outcomes.cc sumo_ssm.cc sumo_outputs.cc sumo_options.cc
          gui_settings.cc run_folder.cc fault_settings.cc fault_injection.cc faulty_backend.cc
  DEPS overtake::control overtake::config overtake::io nlohmann_json::nlohmann_json)

# Without SUMO (OVERTAKE_WITH_SUMO=OFF, e.g. the fuzz build) only the SUMO-free part exists.
if(NOT OVERTAKE_WITH_SUMO)
  return()
endif()

find_library(SUMOCPP_LIBRARY NAMES sumocpp REQUIRED)
find_library(TRACICPP_LIBRARY NAMES tracicpp REQUIRED)
find_path(SUMO_INCLUDE_DIR NAMES libsumo/libsumo.h REQUIRED)  # libtraci.h beside it

# Both SUMO bindings in one library: libsumo (SUMO in process) and libtraci (sumo-gui over
# TraCI, `overtake simulate --gui`). Their headers meet in no translation unit
# (sim/sumo_api_world.h); the symbols the two libraries share are the same SUMO 1.15 code.
overtake_add_library(overtake_sim overtake::sim
  SOURCES network.cc libsumo_world.cc traci_world.cc gui_process.cc closed_loop.cc run.cc
  DEPS overtake::sim_core overtake::solver_config overtake::io
  PRIVATE_DEPS ${SUMOCPP_LIBRARY} ${TRACICPP_LIBRARY})
target_include_directories(overtake_sim PRIVATE ${SUMO_INCLUDE_DIR})

# `overtake simulate`, linked into the overtake binary by cli/CMakeLists.txt.
overtake_add_library(overtake_sim_cli overtake::sim_cli
  SOURCES ${PROJECT_SOURCE_DIR}/cli/simulate_command.cc
  DEPS overtake::sim CLI11::CLI11)
