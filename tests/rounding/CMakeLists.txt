# Rounding-specific tests of `ipopt-round` / `nlopt-round` (the generic backend suite is tests/backends/).
if(TARGET overtake_rounding)
  overtake_add_test(rounding_unit_test
    SOURCES rounding_unit_test.cc rounding_quality_test.cc
    LIBS overtake::rounding overtake::solvers overtake::test_support
    LABELS unit TIMEOUT 120)
  # Every instance of data/instances against bnb: bound <= optimum, plans feasible, statuses.
  overtake_add_test(rounding_crosscheck_test
    SOURCES rounding_crosscheck_test.cc
    LIBS overtake::rounding overtake::solvers overtake::test_support
    LABELS crosscheck TIMEOUT 1800)
endif()
