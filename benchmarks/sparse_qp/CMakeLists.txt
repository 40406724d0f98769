# Dense vs sparse node-QP path in bnb over H = 10..160 (the crossover in docs/decisions/qp.md).
add_executable(sparse_qp_benchmark sparse_qp_benchmark.cc)
target_link_libraries(sparse_qp_benchmark PRIVATE overtake::solvers benchmark::benchmark)
target_include_directories(sparse_qp_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(sparse_qp_benchmark PRIVATE OVERTAKE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
overtake_target_defaults(sparse_qp_benchmark)
