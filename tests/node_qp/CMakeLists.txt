# The two node-QP paths (dense condensed, sparse CHOLMOD) against each other.
overtake_add_test(node_qp_agreement_test SOURCES node_qp_agreement_test.cc
  LIBS overtake::node_qp overtake::test_support LABELS unit TIMEOUT 120)
