# The backend interface, statuses and settings every backend builds on.
overtake_add_library(overtake_solvers_api overtake::solvers_api
  SOURCES status.cc solution.cc settings.cc search_limits.cc backend.cc
  DEPS overtake::formulation overtake::config overtake::io)

# Backends, one directory each (qp/ is the project's QP solver they share).
overtake_add_subdirectories()

# The registry: the only target that knows every backend.
set(OVERTAKE_BACKEND_LIBS "")
foreach(lib overtake_enumeration overtake_bnb overtake_rounding)
  if(TARGET ${lib})
    list(APPEND OVERTAKE_BACKEND_LIBS ${lib})
  endif()
endforeach()
overtake_add_library(overtake_solvers overtake::solvers
  SOURCES registry.cc
  DEPS overtake::solvers_api ${OVERTAKE_BACKEND_LIBS})

# Backend creation from a run configuration (solver.backend, [solver.<backend>]).
overtake_add_library(overtake_solver_config overtake::solver_config
  SOURCES backend_from_config.cc
  DEPS overtake::solvers overtake::config)
