overtake_add_subdirectories()

# unit_test_programs: every program of `ctest -L unit` in one target, which scripts/mutants.sh
# builds in its copy of the tree. One target, not a list of them: CMake's Makefiles build the
# targets of one `cmake --build --target a b ...` one after another (.NOTPARALLEL).
get_property(overtake_unit_programs GLOBAL PROPERTY OVERTAKE_UNIT_TEST_PROGRAMS)
add_custom_target(unit_test_programs)
if(overtake_unit_programs)
  add_dependencies(unit_test_programs ${overtake_unit_programs})
endif()
