# Sweep and report: unit tests (grid expansion, sweep-file errors, seed statistics,
# aggregation; no SUMO) and one tiny end-to-end sweep + report (label sumo).
if(TARGET overtake_experiments)
  overtake_add_test(experiments_unit_test
    SOURCES sweep_spec_test.cc grid_test.cc point_validation_test.cc seed_statistics_test.cc aggregation_test.cc
    LIBS overtake::experiments
    LABELS unit TIMEOUT 60)
  overtake_add_test(experiments_sweep_sumo_test SOURCES sweep_end_to_end_test.cc
    LIBS nlohmann_json::nlohmann_json LABELS sumo TIMEOUT 600)
  target_compile_definitions(experiments_sweep_sumo_test PRIVATE
    OVERTAKE_BINARY="$<TARGET_FILE:overtake>" OVERTAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(experiments_sweep_sumo_test overtake)
endif()
