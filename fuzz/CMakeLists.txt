# libFuzzer targets (OVERTAKE_FUZZ=ON, clang; `make fuzz`, fuzz/README.md). They need no SUMO:
# the run config and sweep readers live in overtake_sim_core and overtake_experiments.
if(NOT TARGET overtake_experiments)
  add_subdirectory(${PROJECT_SOURCE_DIR}/experiments ${PROJECT_BINARY_DIR}/experiments)
endif()

# overtake_add_fuzzer(NAME SOURCES... LIBS ...): an executable linked with libFuzzer's main.
function(overtake_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE OVERTAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  overtake_target_defaults(${name})
  list(APPEND OVERTAKE_FUZZERS ${name})
  set(OVERTAKE_FUZZERS ${OVERTAKE_FUZZERS} PARENT_SCOPE)
endfunction()

set(OVERTAKE_FUZZERS "")
overtake_add_fuzzer(fuzz_instance_json SOURCES instance_json_fuzzer.cc LIBS overtake::formulation)
overtake_add_fuzzer(fuzz_run_config SOURCES run_config_fuzzer.cc LIBS overtake::sim_core overtake::solver_config)
overtake_add_fuzzer(fuzz_sweep_spec SOURCES sweep_spec_fuzzer.cc LIBS overtake::experiments)
overtake_add_fuzzer(fuzz_exact_agreement SOURCES exact_agreement_fuzzer.cc small_instance.cc LIBS overtake::solvers)
add_custom_target(fuzzers DEPENDS ${OVERTAKE_FUZZERS})
