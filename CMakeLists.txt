cmake_minimum_required(VERSION 3.22)
project(overtake VERSION 0.1.0 LANGUAGES CXX)

option(BUILD_TESTING "Build the GoogleTest suites" ON)
option(BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
option(OVERTAKE_WITH_SUMO "Build the SUMO simulation layer (libsumocpp)" ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
include(cmake/ccache.cmake)  # before any target: the launcher is a property set at creation
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(NLopt REQUIRED)
# CHOLMOD (libsuitesparse-dev): Debian's SuiteSparse 5 ships neither CMake nor pkg-config files.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(SuiteSparse::CHOLMOD UNKNOWN IMPORTED)
set_target_properties(SuiteSparse::CHOLMOD PROPERTIES IMPORTED_LOCATION ${CHOLMOD_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${CHOLMOD_INCLUDE_DIR})

include(cmake/overtake_helpers.cmake)
include(cmake/sanitizers.cmake)

add_subdirectory(io)
add_subdirectory(formulation)
add_subdirectory(config)
add_subdirectory(solvers)
add_subdirectory(control)
# sim/ always gives overtake_sim_core (no SUMO); its SUMO side only with OVERTAKE_WITH_SUMO.
if(EXISTS ${PROJECT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()
add_subdirectory(cli)
# `import overtake` (python/, the top floor with cli/): needs the experiments layer (a SUMO
# build); never under sanitizers, whose runtime a plain python3 does not load first.
option(OVERTAKE_PYTHON "Build the Python module (pybind11) and its pytest tests" ON)
if(OVERTAKE_PYTHON AND TARGET overtake_experiments AND NOT OVERTAKE_SANITIZE)
  add_subdirectory(python)
elseif(OVERTAKE_PYTHON)
  message(STATUS "overtake: no Python module in this build (needs SUMO and no OVERTAKE_SANITIZE)")
endif()

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
if(OVERTAKE_FUZZ)
  add_subdirectory(fuzz)
endif()
