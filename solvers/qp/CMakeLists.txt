overtake_add_library(overtake_qp overtake::qp
  SOURCES qp_problem.cc qp_settings.cc qp_result.cc kkt_residuals.cc constraint_set.cc
          active_set_factorization.cc dual_active_set.cc active_set_solver.cc dual_bound.cc
  DEPS Eigen3::Eigen overtake::formulation)
