add_library(overtake_qp_test_support STATIC random_qp.cc kkt_check.cc)
target_include_directories(overtake_qp_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(overtake_qp_test_support PUBLIC overtake::qp overtake::formulation)
overtake_target_defaults(overtake_qp_test_support)

set(QP_TEST_LIBS overtake_qp_test_support overtake::qp overtake::nlp)

overtake_add_test(qp_active_set_vs_ipopt_test SOURCES active_set_vs_ipopt_test.cc LIBS ${QP_TEST_LIBS}
  LABELS unit TIMEOUT 60)
overtake_add_test(qp_warm_start_test SOURCES warm_start_test.cc sibling_cache_test.cc LIBS ${QP_TEST_LIBS} LABELS unit TIMEOUT 60)
overtake_add_test(qp_active_set_unit_test SOURCES active_set_unit_test.cc LIBS ${QP_TEST_LIBS}
  LABELS unit TIMEOUT 60)
overtake_add_test(qp_no_allocation_test SOURCES no_allocation_test.cc LIBS ${QP_TEST_LIBS} LABELS unit TIMEOUT 60)
overtake_add_test(nlp_ipopt_qp_test SOURCES ipopt_qp_test.cc LIBS ${QP_TEST_LIBS} LABELS unit TIMEOUT 60)

# The same comparison on thousands of QPs per family.
overtake_add_test(qp_active_set_vs_ipopt_crosscheck SOURCES active_set_vs_ipopt_test.cc LIBS ${QP_TEST_LIBS}
  LABELS crosscheck TIMEOUT 1800)
target_compile_definitions(qp_active_set_vs_ipopt_crosscheck PRIVATE OVERTAKE_QP_CASES_PER_FAMILY=1500)
