find_package(benchmark REQUIRED)
add_executable(deroa_map_bench map_bench.cpp)
target_link_libraries(deroa_map_bench PRIVATE deroa::mapbuild benchmark::benchmark)
deroa_target_defaults(deroa_map_bench)

add_executable(deroa_planner_bench planner_bench.cpp)
target_link_libraries(deroa_planner_bench PRIVATE deroa::planner deroa::mapbuild benchmark::benchmark)
target_compile_definitions(deroa_planner_bench PRIVATE DEROA_SAMPLES="${PROJECT_SOURCE_DIR}/samples")
deroa_target_defaults(deroa_planner_bench)

# The beam-search reference of the moving-target benchmark (tools/moving-target-benchmark.sh).
add_executable(deroa_moving_target_reference moving_target_reference.cpp)
target_link_libraries(deroa_moving_target_reference PRIVATE deroa::planner deroa::mapbuild)
deroa_target_defaults(deroa_moving_target_reference)
