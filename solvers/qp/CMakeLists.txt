overtake_add_library(overtake_qp overtake::qp
  SOURCES qp_problem.cc qp_settings.cc qp_result.cc kkt_residuals.cc constraint_set.cc
          active_set_factorization.cc dual_active_set.cc active_set_common.cc active_set_solver.cc dual_bound.cc
  DEPS Eigen3::Eigen overtake::formulation)

# The sparse path (banded KKT on CHOLMOD) for long horizons.
overtake_add_library(overtake_sparse_qp overtake::sparse_qp
  SOURCES sparse_qp_problem.cc sparse_constraint_set.cc cholmod_ldl.cc working_set_kkt.cc
          sparse_dual_active_set.cc sparse_active_set_solver.cc
  DEPS overtake::qp PRIVATE_DEPS SuiteSparse::CHOLMOD)
