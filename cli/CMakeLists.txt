# The experiments library (sweep, report) needs the simulation layer (a sweep runs
# overtake-simulate); added here unless the top-level CMakeLists.txt already did. Without
# SUMO, fuzz/ adds it for the sweep-file fuzzer only.
if(TARGET overtake_sim AND NOT TARGET overtake_experiments)
  add_subdirectory(${PROJECT_SOURCE_DIR}/experiments ${PROJECT_BINARY_DIR}/experiments)
endif()
# `overtake` links no SUMO: `overtake simulate` forwards to `overtake-simulate`, the one
# executable that does (simulate_forwarder.h), so that solve, backends, sweep and report start
# without loading libsumo's ~200 shared libraries.
set(OVERTAKE_CLI_SOURCES main.cc solve_command.cc backends_command.cc simulate_forwarder.cc)
set(OVERTAKE_CLI_LIBS overtake::solver_config CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET overtake_experiments)
  list(APPEND OVERTAKE_CLI_SOURCES sweep_command.cc report_command.cc)
  list(APPEND OVERTAKE_CLI_LIBS overtake_experiments)
endif()
# `overtake --version`: the project version and the commit the build was configured from
# (empty outside a git checkout; rerun cmake to refresh it after new commits).
find_package(Git QUIET)
set(OVERTAKE_GIT_COMMIT "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE OVERTAKE_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/cli/version.h @ONLY)
add_executable(overtake ${OVERTAKE_CLI_SOURCES})
target_link_libraries(overtake PRIVATE ${OVERTAKE_CLI_LIBS})
target_include_directories(overtake PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
if(TARGET overtake_sim_cli)
  target_compile_definitions(overtake PRIVATE OVERTAKE_WITH_SIM)
  add_executable(overtake-simulate simulate_main.cc)
  target_link_libraries(overtake-simulate PRIVATE overtake_sim_cli CLI11::CLI11)
  target_include_directories(overtake-simulate PRIVATE ${PROJECT_SOURCE_DIR})
  overtake_target_defaults(overtake-simulate)
  add_dependencies(overtake overtake-simulate)  # `overtake simulate` needs it beside `overtake`
endif()
if(TARGET overtake_experiments)
  target_compile_definitions(overtake PRIVATE OVERTAKE_WITH_EXPERIMENTS)
endif()
overtake_target_defaults(overtake)
