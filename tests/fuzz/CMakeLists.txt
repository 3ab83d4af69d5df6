# libFuzzer targets (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DDEROA_FUZZ=ON
# (DEROA_FUZZ adds fuzzer-no-link to DEROA_SANITIZE so the libraries are instrumented).
foreach(target region_yaml mission_yaml manifest geojson geotiff mission_json flown_tracks
               reports live_events)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE deroa::mapbuild deroa::planner)
  deroa_target_defaults(fuzz_${target})
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The mission reader (planner) and the export library.
target_link_libraries(fuzz_mission_json PRIVATE deroa::export)
# The flight-log readers (deroa update).
target_link_libraries(fuzz_flown_tracks PRIVATE deroa::feedback)
target_link_libraries(fuzz_reports PRIVATE deroa::feedback)
target_link_libraries(fuzz_live_events PRIVATE deroa::feedback)
