# The `overtake` binary's conventions: --version and the exit-code table (fast: no SUMO runs).
overtake_add_cli_test(cli_exit_codes_test SOURCES exit_codes_test.cc LABELS unit TIMEOUT 60)
target_compile_definitions(cli_exit_codes_test PRIVATE OVERTAKE_PROJECT_VERSION="${PROJECT_VERSION}")
if(TARGET overtake_sim_cli)
  target_compile_definitions(cli_exit_codes_test PRIVATE OVERTAKE_TEST_SIMULATE)
endif()
