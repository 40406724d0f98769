# Sweep and report: unit tests (grid expansion, sweep-file errors, seed statistics,
# aggregation; no SUMO) and one tiny end-to-end sweep + report (label sumo).
if(TARGET overtake_experiments)
  overtake_add_test(experiments_unit_test
    SOURCES sweep_spec_test.cc grid_test.cc point_validation_test.cc seed_statistics_test.cc aggregation_test.cc
            toml_text_test.cc
    LIBS overtake::experiments
    LABELS unit TIMEOUT 60)
  overtake_add_cli_test(experiments_sweep_sumo_test SOURCES sweep_end_to_end_test.cc LABELS sumo TIMEOUT 600)
endif()
