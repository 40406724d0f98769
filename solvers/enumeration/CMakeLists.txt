overtake_add_library(overtake_enumeration overtake::enumeration
  SOURCES lane_sequences.cc side_search.cc enum_backend.cc
  DEPS overtake::solvers_api overtake::node_qp)
