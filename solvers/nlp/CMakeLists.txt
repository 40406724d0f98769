overtake_add_library(overtake_nlp overtake::nlp
  SOURCES ipopt_qp.cc sparse_qp_tnlp.cc
  DEPS overtake::formulation
  PRIVATE_DEPS PkgConfig::IPOPT)
