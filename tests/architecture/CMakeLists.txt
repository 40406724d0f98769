# The floors (README, "Layout"): no file includes a higher floor.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME include_floors_test COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/floors_test.py)
set_tests_properties(include_floors_test PROPERTIES LABELS unit TIMEOUT 60)
