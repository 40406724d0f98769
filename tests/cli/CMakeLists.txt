# The `overtake` binary's conventions: --version and the exit-code table (fast: no SUMO runs).
overtake_add_cli_test(cli_exit_codes_test SOURCES exit_codes_test.cc LABELS unit TIMEOUT 60)
target_compile_definitions(cli_exit_codes_test PRIVATE OVERTAKE_PROJECT_VERSION="${PROJECT_VERSION}")
if(TARGET overtake_sim_cli)
  target_compile_definitions(cli_exit_codes_test PRIVATE OVERTAKE_TEST_SIMULATE)
endif()
# Every subcommand on bad input (missing, folder, unreadable, malformed, unknown key, out of
# range, an output folder with other files): code, message, nothing changed.
overtake_add_cli_test(cli_bad_input_test SOURCES bad_input_test.cc LABELS unit TIMEOUT 60)
if(TARGET overtake_sim_cli)
  target_compile_definitions(cli_bad_input_test PRIVATE OVERTAKE_TEST_SIMULATE)
endif()
if(TARGET overtake_experiments)
  target_compile_definitions(cli_bad_input_test PRIVATE OVERTAKE_TEST_EXPERIMENTS)
endif()
