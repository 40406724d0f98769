# Unit tests of the controller stack (no SUMO): sensing, V2V, prediction, selection,
# instance building, the controller and its fallbacks.
overtake_add_test(control_perception_test SOURCES perception_test.cc LIBS overtake::control LABELS unit TIMEOUT 60)
overtake_add_test(control_controller_test SOURCES controller_test.cc LIBS overtake::control LABELS unit TIMEOUT 60)
overtake_add_test(control_candidate_problems_test SOURCES candidate_problems_test.cc
                  LIBS overtake::control overtake::solvers overtake::test_support LABELS unit TIMEOUT 120)
overtake_add_test(control_shared_plans_test SOURCES shared_plans_test.cc LIBS overtake::control LABELS unit TIMEOUT 60)
overtake_add_test(control_coverage_test SOURCES coverage_test.cc
                  LIBS overtake::control overtake::solvers LABELS unit TIMEOUT 60)
overtake_add_test(control_needed_sight_test SOURCES needed_sight_test.cc
                  LIBS overtake::control overtake::solvers LABELS unit TIMEOUT 60)
overtake_add_test(control_contingency_test SOURCES contingency_test.cc
                  LIBS overtake::control overtake::solvers LABELS unit TIMEOUT 60)
overtake_add_test(control_time_grid_test SOURCES time_grid_test.cc LIBS overtake::control LABELS unit TIMEOUT 60)
overtake_add_test(control_queue_prediction_test SOURCES queue_prediction_test.cc LIBS overtake::control LABELS unit TIMEOUT 60)
