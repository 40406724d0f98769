# Unit tests of the simulation layer (no SUMO), and SUMO integration runs (label sumo).
overtake_add_test(sim_perception_test SOURCES perception_test.cc LIBS overtake::sim_core LABELS unit TIMEOUT 60)
overtake_add_test(sim_control_events_test SOURCES control_events_test.cc LIBS overtake::sim_core LABELS unit TIMEOUT 60)
if(TARGET overtake_sim)
  overtake_add_test(sim_sumo_integration_test SOURCES sumo_integration_test.cc
    LIBS nlohmann_json::nlohmann_json LABELS sumo TIMEOUT 900)
  target_compile_definitions(sim_sumo_integration_test PRIVATE
    OVERTAKE_BINARY="$<TARGET_FILE:overtake>" OVERTAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(sim_sumo_integration_test overtake)
endif()
