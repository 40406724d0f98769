# Warnings and language level for every project target. OVERTAKE_WERROR=ON (CI, .ci/run) makes
# every warning an error, so that the build stays warning-free.
option(OVERTAKE_WERROR "Treat compiler warnings as errors" OFF)
function(overtake_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(OVERTAKE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # Release keeps assertions: the toolkit's invariants are checked in every build.
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-UNDEBUG>)
endfunction()

# overtake_add_library(NAME ALIAS SOURCES... [DEPS ...])
function(overtake_add_library name alias)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  add_library(${alias} ALIAS ${name})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  # Position-independent, so that the Python module (a shared object, python/) can link them.
  # In the executables, x86-64 linkers relax the GOT loads of their own symbols to direct ones.
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  overtake_target_defaults(${name})
endfunction()

# overtake_add_test(NAME SOURCES... [LIBS ...] [LABELS ...] [TIMEOUT s])
# Every test carries a label: `unit` for the fast default suite; `sumo`, `crosscheck`, ... otherwise.
function(overtake_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  overtake_target_defaults(${name})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
  if("unit" IN_LIST ARG_LABELS)
    set_property(GLOBAL APPEND PROPERTY OVERTAKE_UNIT_TEST_PROGRAMS ${name})
  endif()
endfunction()

# Adds every immediate subdirectory of the current source dir that has a CMakeLists.txt.
function(overtake_add_subdirectories)
  file(GLOB children RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child ${children})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()

# overtake_add_cli_test(NAME SOURCES... [LIBS ...] [LABELS ...] [TIMEOUT s]): a test that runs the
# `overtake` binary (its path in OVERTAKE_BINARY, the source tree in OVERTAKE_SOURCE_DIR).
function(overtake_add_cli_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  overtake_add_test(${name} SOURCES ${ARG_SOURCES} LIBS ${ARG_LIBS} nlohmann_json::nlohmann_json
                    LABELS ${ARG_LABELS} TIMEOUT ${ARG_TIMEOUT})
  target_compile_definitions(${name} PRIVATE
    OVERTAKE_BINARY="$<TARGET_FILE:overtake>" OVERTAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} overtake)
endfunction()
