# generate_instances: writes the public instance set data/instances/inst-NNN.json.
add_executable(generate_instances generate_instances.cc)
target_link_libraries(generate_instances PRIVATE overtake::test_support overtake::formulation
                                                 nlohmann_json::nlohmann_json)
overtake_target_defaults(generate_instances)
