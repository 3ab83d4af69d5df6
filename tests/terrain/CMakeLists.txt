deroa_add_test_suite(deroa_terrain_tests
  terrain_model_test.cpp
  terrain_bundle_test.cpp
  dem_checks_test.cpp
  occlusion_test.cpp
  terrain_cli_test.cpp
)
target_include_directories(deroa_terrain_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# deroa_cli holds the TerrainLineOfSight adapter (planner ↔ geometry::TerrainModel).
target_link_libraries(deroa_terrain_tests PRIVATE deroa_cli deroa::mapbuild deroa::planner
                      deroa::geometry GDAL::GDAL)
add_dependencies(deroa_terrain_tests deroa)
