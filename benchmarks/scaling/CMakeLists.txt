# Solve time of every backend over H (Ts scaled or fixed) and over the number of vehicles,
# with fitted growth exponents (issue 13). The scenes come from the test-support generators,
# so the benchmark needs BUILD_TESTING.
if(TARGET overtake_test_support)
  add_executable(scaling_benchmark scaling_benchmark.cc)
  target_link_libraries(scaling_benchmark PRIVATE overtake::solvers overtake::test_support overtake::io
                                                  nlohmann_json::nlohmann_json benchmark::benchmark)
  target_include_directories(scaling_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
  overtake_target_defaults(scaling_benchmark)
endif()
