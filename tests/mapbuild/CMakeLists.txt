deroa_add_test_suite(deroa_mapbuild_tests
  bundle_test.cpp
  config_test.cpp
  distance_rings_test.cpp
  factors_test.cpp
  fusion_test.cpp
  gaussian_buffer_test.cpp
  history_build_test.cpp
  history_density_test.cpp
  map_builder_test.cpp
  prior_layer_test.cpp
  road_burning_test.cpp
  search_area_test.cpp
  sha256_test.cpp
  vector_filter_test.cpp
)
target_include_directories(deroa_mapbuild_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(deroa_mapbuild_tests PRIVATE deroa::mapbuild deroa::geometry GDAL::GDAL)
