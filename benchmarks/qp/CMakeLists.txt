# The MPC-shaped problems come from the QP tests' generator (one definition for tests and benchmarks).
add_executable(qp_benchmark qp_benchmark.cc ${PROJECT_SOURCE_DIR}/tests/qp/random_qp.cc)
target_include_directories(qp_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(qp_benchmark PRIVATE overtake::qp benchmark::benchmark)
overtake_target_defaults(qp_benchmark)
