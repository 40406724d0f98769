# Latency and optimality gap of `ipopt-round` and `nlopt-round` against `bnb` on data/instances.
if(TARGET overtake_rounding)
  add_executable(rounding_benchmark rounding_benchmark.cc)
  target_link_libraries(rounding_benchmark PRIVATE overtake::solvers overtake::formulation benchmark::benchmark)
  target_include_directories(rounding_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(rounding_benchmark PRIVATE
    OVERTAKE_INSTANCE_DIR="${PROJECT_SOURCE_DIR}/data/instances")
  overtake_target_defaults(rounding_benchmark)
endif()
