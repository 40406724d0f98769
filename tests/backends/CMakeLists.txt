# The parameterized contract over every registered backend (fast).
overtake_add_test(backend_contract_test
  SOURCES backend_contract_test.cc
  LIBS overtake::solvers overtake::test_support
  LABELS unit)

# bnb against full enumeration on hundreds of instances, and at paper size.
overtake_add_test(exact_agreement_test
  SOURCES exact_agreement_test.cc
  LIBS overtake::solvers overtake::test_support
  LABELS crosscheck
  TIMEOUT 900)
