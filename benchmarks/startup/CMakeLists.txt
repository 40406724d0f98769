# Start-up of the `overtake` commands as whole processes (fork, exec, load, run, exit).
add_executable(startup_benchmark startup_benchmark.cc)
target_link_libraries(startup_benchmark PRIVATE benchmark::benchmark)
target_compile_definitions(startup_benchmark PRIVATE
  OVERTAKE_BINARY="$<TARGET_FILE:overtake>" OVERTAKE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_dependencies(startup_benchmark overtake)
overtake_target_defaults(startup_benchmark)
