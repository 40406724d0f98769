# The paper's CAV controller stack, SUMO-free: sensing with occlusion, tracks, V2V, prediction,
# vehicle selection, the instance builder and the controller with its fallbacks.
overtake_add_library(overtake_control overtake::control
  SOURCES settings.cc sensing.cc tracks.cc v2v.cc prediction.cc selection.cc instance_builder.cc
          controller.cc perception.cc
  DEPS overtake::formulation overtake::solvers_api)
