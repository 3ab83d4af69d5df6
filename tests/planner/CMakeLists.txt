deroa_add_test_suite(deroa_planner_tests
  bayes_test.cpp
  config_test.cpp
  de_optimizer_test.cpp
  determinism_test.cpp
  discovery_test.cpp
  faults_test.cpp
  footprint_test.cpp
  kinematics_test.cpp
  reward_test.cpp
  rng_test.cpp
  simplify_test.cpp
  planner_contract_test.cpp
  statistics_test.cpp
  timing_test.cpp
  trajectory_test.cpp
)
target_link_libraries(deroa_planner_tests PRIVATE deroa::planner)
