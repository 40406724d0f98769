# Shared test scenes and the seeded random instance generator (overtake::test_support).
overtake_add_library(overtake_test_support overtake::test_support
  SOURCES scenes.cc random_instance.cc random_plan.cc infeasibility.cc scaling_scenes.cc
  DEPS overtake::formulation)

overtake_add_test(test_support_test
  SOURCES random_instance_test.cc infeasibility_test.cc scaling_scenes_test.cc
  LIBS overtake::test_support
  LABELS unit)

# The data-set generator lives in data/generator/. Until the top-level CMakeLists.txt adds
# `add_subdirectory(data/generator)`, it is built from here (so it needs BUILD_TESTING).
if(NOT TARGET generate_instances)
  add_subdirectory(${PROJECT_SOURCE_DIR}/data/generator ${PROJECT_BINARY_DIR}/data/generator)
endif()
