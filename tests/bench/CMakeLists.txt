find_package(benchmark REQUIRED)
add_executable(deroa_map_bench map_bench.cpp)
target_link_libraries(deroa_map_bench PRIVATE deroa::mapbuild benchmark::benchmark)
deroa_target_defaults(deroa_map_bench)
