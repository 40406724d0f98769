# The Python module's pytest suites (tests/python/test_*.py), one CTest test per file, run by the
# interpreter the module was built for with PYTHONPATH=build/python (python/CMakeLists.txt), each
# with its own pytest folder (runs, sweeps, figures): build/tests/python/<test>.tmp.
# Label `python` on all; `sumo` as well on the ones that run simulations. None is `unit`: the
# sanitizer build (make test-sanitize runs ctest -L unit) has no Python module.
if(NOT TARGET overtake_python)
  return()
endif()

# overtake_add_pytest(NAME FILE LABELS... TIMEOUT s)
function(overtake_add_pytest name file)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS" ${ARGN})
  add_test(NAME ${name}
           COMMAND ${OVERTAKE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/${name}.tmp ${CMAKE_CURRENT_SOURCE_DIR}/${file}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "python;${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "PYTHONPATH=${OVERTAKE_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;OVERTAKE_BINARY=$<TARGET_FILE:overtake>")
endfunction()

overtake_add_pytest(python_instance_test test_instance.py TIMEOUT 60)
overtake_add_pytest(python_bad_input_test test_bad_input.py TIMEOUT 60)
overtake_add_pytest(python_solve_agreement_test test_solve_agreement.py TIMEOUT 300)
overtake_add_pytest(python_runs_test test_runs.py LABELS sumo TIMEOUT 300)
overtake_add_pytest(python_examples_test test_examples.py LABELS sumo TIMEOUT 600)
overtake_add_pytest(python_failed_attempts_test test_failed_attempts.py TIMEOUT 60)
