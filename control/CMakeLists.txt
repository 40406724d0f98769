# The paper's CAV controller stack, SUMO-free: sensing with occlusion, tracks, V2V, prediction,
# vehicle selection, the instance builder, the controller with its fallbacks, and the safe
# profile (candidate problems with virtual obstacles, the safety shield).
overtake_add_library(overtake_control overtake::control
  SOURCES settings.cc sensing.cc tracks.cc v2v.cc prediction.cc selection.cc instance_builder.cc
          situation.cc coverage.cc relay.cc safe_distance.cc stay_plan.cc virtual_obstacles.cc candidate_problems.cc
          safety_shield.cc controller.cc contingency.cc needed_sight.cc perception.cc shared_plans.cc plan_prediction.cc queue_prediction.cc
  DEPS overtake::formulation overtake::solvers_api)
