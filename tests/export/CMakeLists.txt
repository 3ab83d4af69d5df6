deroa_add_test_suite(deroa_export_tests
  crs_transform_test.cpp
  export_bad_input_test.cpp
  export_formats_test.cpp
  export_sorties_test.cpp
)
target_link_libraries(deroa_export_tests PRIVATE deroa::export GDAL::GDAL Eigen3::Eigen)
add_dependencies(deroa_export_tests deroa)
