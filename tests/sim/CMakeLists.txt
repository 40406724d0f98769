# Unit tests of the SUMO side that need no SUMO (events, collisions, metrics, demand, outputs,
# safety measures and the readers of SUMO's SSM output),
# and SUMO integration runs (label sumo).
overtake_add_test(sim_events_metrics_test SOURCES events_metrics_test.cc event_recount_test.cc LIBS overtake::sim_core LABELS unit TIMEOUT 60)
overtake_add_test(sim_time_grid_test SOURCES time_grid_test.cc LIBS overtake::sim_core LABELS unit TIMEOUT 60)
overtake_add_test(sim_safety_measures_test SOURCES safety_measures_test.cc LIBS overtake::sim_core LABELS unit TIMEOUT 60)
# The SUMO options of a run, sim.sumo_outputs and run.sumocfg, without SUMO.
overtake_add_test(sim_sumo_options_test SOURCES sumo_options_test.cc LIBS overtake::sim_core LABELS unit TIMEOUT 60)
if(TARGET overtake_sim)
  overtake_add_cli_test(sim_sumo_integration_test SOURCES sumo_integration_test.cc LABELS sumo TIMEOUT 900)
  # Hand-built scenes for the safe profile's mechanisms and a regression run (about 20 s).
  overtake_add_cli_test(sim_safe_controller_scenes_test SOURCES safe_controller_scenes_test.cc
                        LIBS overtake::control LABELS sumo TIMEOUT 180)
  # Cooperative perception of the oncoming lane: a rear cover closing the chain, a hidden HDV (about 10 s).
  overtake_add_cli_test(sim_cooperative_perception_scenes_test SOURCES cooperative_perception_scenes_test.cc
                        LABELS sumo TIMEOUT 180)
  # Plan sharing: a follower braking on its leader's plan, two CAVs contending for one stretch (about 5 s).
  overtake_add_cli_test(sim_plan_sharing_scenes_test SOURCES plan_sharing_scenes_test.cc LABELS sumo TIMEOUT 120)
  # Faults in the loop: failing and timed-out solves, vanishing vehicles, lost and late V2V,
  # an infeasible first period, dropped lane changes (about 2 min).
  overtake_add_cli_test(sim_faults_in_loop_test SOURCES faults_in_loop_test.cc LABELS sumo TIMEOUT 600)
  # SUMO's own outputs read by sumo-tools, run.sumocfg accepted by sumo (about 10 s).
  overtake_add_cli_test(sim_sumo_formats_test SOURCES sumo_formats_test.cc LABELS sumo TIMEOUT 180)
  # --gui under Xvfb: screenshots and the same metrics as in process (label gui; skips without
  # xvfb-run, sumo-gui or ImageMagick).
  overtake_add_cli_test(sim_gui_test SOURCES gui_test.cc LABELS gui TIMEOUT 300)
endif()
