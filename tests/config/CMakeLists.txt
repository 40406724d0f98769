overtake_add_test(config_test
  SOURCES config_test.cc settings_test.cc choice_test.cc
  LIBS overtake::config overtake::solvers_api
  LABELS unit)
