# The scripts' own checks (unit): every Makefile target's programs installed or guarded
# (scripts/check_make_tools.py), and the mutants file reader (scripts/mutants_file.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(name make_tools_test mutants_file_test)
  add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py)
  set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT 60)
endforeach()
