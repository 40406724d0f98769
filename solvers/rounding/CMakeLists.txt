# Relaxation-rounding backends `ipopt-round` and `nlopt-round` (one shared pipeline).
if(TARGET NLopt::nlopt_cxx)
  set(OVERTAKE_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  set(OVERTAKE_NLOPT_TARGET NLopt::nlopt)  # nlopt.hpp is header-only over the C library
endif()
overtake_add_library(overtake_rounding overtake::rounding
  SOURCES pipeline_settings.cc relaxation.cc relax_and_round.cc polish.cc sweep_and_repair.cc
          relaxation_rounding.cc ipopt_relaxation.cc nlopt_relaxation.cc ipopt_round_backend.cc
          nlopt_round_backend.cc
  DEPS overtake::solvers_api overtake::formulation overtake::qp overtake::nlp Eigen3::Eigen
  PRIVATE_DEPS ${OVERTAKE_NLOPT_TARGET})
