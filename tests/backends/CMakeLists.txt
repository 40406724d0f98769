# The parameterized contract over every registered backend (fast).
overtake_add_test(backend_contract_test
  SOURCES backend_contract_test.cc
  LIBS overtake::solvers overtake::test_support
  LABELS unit)

# The same contract on 300 random instances per backend (every fourth with weights.smooth = 0).
overtake_add_test(backend_contract_crosscheck
  SOURCES backend_contract_test.cc
  LIBS overtake::solvers overtake::test_support
  LABELS crosscheck
  TIMEOUT 900)
target_compile_definitions(backend_contract_crosscheck PRIVATE OVERTAKE_CONTRACT_INSTANCES=300)

# bnb against full enumeration on hundreds of instances, and at paper size.
overtake_add_test(exact_agreement_test
  SOURCES exact_agreement_test.cc
  LIBS overtake::solvers overtake::test_support
  LABELS crosscheck
  TIMEOUT 900)

# bnb and enum on the dense and the sparse node-QP path: the same answers.
overtake_add_test(qp_path_agreement_test
  SOURCES qp_path_agreement_test.cc
  LIBS overtake::solvers overtake::test_support
  LABELS unit
  TIMEOUT 300)

# Independent oracles at unit speed (a few seconds): a slice of the exact agreement suite on
# hard scenes with bound certificates, and plans against hand-computed margins.
overtake_add_test(backend_oracles_test
  SOURCES exact_slice_test.cc margin_in_plans_test.cc
  LIBS overtake::solvers overtake::test_support
  LABELS unit TIMEOUT 120)

# The resolved config of BackendFromConfig reads back, choice settings included.
overtake_add_test(backend_from_config_test
  SOURCES backend_from_config_test.cc
  LIBS overtake::solver_config
  LABELS unit)

# Tiny objective weights (the fuzzer's flat LP): solved exactly, reported in the instance's units.
overtake_add_test(backend_tiny_weights_test
  SOURCES tiny_weights_test.cc
  LIBS overtake::solvers overtake::test_support
  LABELS unit TIMEOUT 60)

# bnb's joint (s, u) presolve: hand-computed sets, every feasible plan of enum inside the
# presolved options, the root bound below the optimum.
overtake_add_test(bnb_joint_reach_test
  SOURCES joint_reach_test.cc
  LIBS overtake::solvers overtake::bnb overtake::test_support
  LABELS unit TIMEOUT 120)

# bnb's search order: node-limited runs reproducible, their plan and bound around the optimum.
overtake_add_test(bnb_search_test
  SOURCES bnb_search_test.cc
  LIBS overtake::solvers overtake::test_support
  LABELS unit TIMEOUT 120)
