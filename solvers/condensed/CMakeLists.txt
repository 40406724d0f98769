overtake_add_library(overtake_condensed overtake::condensed
  SOURCES condensed_qp.cc
  DEPS overtake::formulation overtake::qp)
