deroa_add_test_suite(deroa_geometry_tests
  atomic_file_test.cpp
  cell_iterators_test.cpp
  geotiff_test.cpp
  iso_time_test.cpp
  grid_spec_test.cpp
  input_file_test.cpp
  polygon_test.cpp
  text_encoding_test.cpp
  yaml_checks_test.cpp
)
target_link_libraries(deroa_geometry_tests PRIVATE deroa::geometry GDAL::GDAL)
target_include_directories(deroa_geometry_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
