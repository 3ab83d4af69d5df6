deroa_add_test_suite(deroa_cli_tests
  map_build_test.cpp
  bad_input_test.cpp
  plan_test.cpp
  report_test.cpp
  loop_test.cpp
  interrupt_test.cpp
  known_target_test.cpp
  mixed_fleet_test.cpp
  moving_target_test.cpp
  progress_test.cpp
  search_area_test.cpp
  prior_layer_test.cpp
  sample_data_test.cpp
)
target_include_directories(deroa_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(deroa_cli_tests PRIVATE GDAL::GDAL Eigen3::Eigen opencv_imgcodecs)
add_dependencies(deroa_cli_tests deroa)
