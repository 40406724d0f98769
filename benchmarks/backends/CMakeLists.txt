# Latency of every backend over instance sets, with ratios to bnb and the control budget.
add_executable(backend_latency_benchmark backend_latency_benchmark.cc)
target_link_libraries(backend_latency_benchmark PRIVATE overtake::solvers benchmark::benchmark)
target_include_directories(backend_latency_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(backend_latency_benchmark PRIVATE OVERTAKE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
overtake_target_defaults(backend_latency_benchmark)
