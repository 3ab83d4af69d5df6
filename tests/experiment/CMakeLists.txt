deroa_add_test_suite(deroa_experiment_tests
  experiment_test.cpp
)
target_link_libraries(deroa_experiment_tests PRIVATE deroa::planner)
add_dependencies(deroa_experiment_tests deroa)
