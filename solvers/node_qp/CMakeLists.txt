overtake_add_library(overtake_node_qp overtake::node_qp
  SOURCES node_qp.cc dense_node_qp.cc sparse_node_qp.cc
  DEPS overtake::formulation overtake::config overtake::solvers_api overtake::condensed overtake::qp overtake::sparse_qp)
