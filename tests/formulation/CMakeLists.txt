overtake_add_test(formulation_test
  SOURCES instance_io_roundtrip_test.cc instance_io_validation_test.cc plan_test.cc
          feasibility_test.cc reachable_set_test.cc big_m_test.cc condensed_model_test.cc dataset_test.cc
          margin_by_hand_test.cc
  LIBS overtake::formulation overtake::test_support nlohmann_json::nlohmann_json
  LABELS unit)
