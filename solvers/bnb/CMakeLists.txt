overtake_add_library(overtake_bnb overtake::bnb
  SOURCES step_options.cc joint_reach.cc disjunctive_search.cc bnb_backend.cc
  DEPS overtake::solvers_api overtake::node_qp)
