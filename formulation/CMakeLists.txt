overtake_add_library(overtake_formulation overtake::formulation
  SOURCES instance.cc plan.cc sparse_qp.cc condensed_model.cc state_model.cc feasibility.cc reachable_set.cc big_m.cc instance_io.cc
  DEPS nlohmann_json::nlohmann_json)
