# Unit tests of the simulation layer (no SUMO), and SUMO integration runs (label sumo).
overtake_add_test(sim_perception_test SOURCES perception_test.cc LIBS overtake::sim_core LABELS unit TIMEOUT 60)
overtake_add_test(sim_control_events_test SOURCES control_events_test.cc LIBS overtake::sim_core LABELS unit TIMEOUT 60)
if(TARGET overtake_sim)
  overtake_add_cli_test(sim_sumo_integration_test SOURCES sumo_integration_test.cc LABELS sumo TIMEOUT 900)
endif()
