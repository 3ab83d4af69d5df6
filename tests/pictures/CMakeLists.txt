deroa_add_test_suite(deroa_picture_tests
  map_picture_test.cpp
  paths_picture_test.cpp
)
target_include_directories(deroa_picture_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/planner)
target_link_libraries(deroa_picture_tests PRIVATE deroa_cli deroa::mapbuild deroa::planner
                      deroa::geometry GDAL::GDAL opencv_imgproc)
