include(GoogleTest)

set(DEROA_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(DEROA_SAMPLES ${PROJECT_SOURCE_DIR}/samples)
# Real geodata lives beside the checkout; tests that need it skip when it is absent.
set(DEROA_SHARED_DATA ${PROJECT_SOURCE_DIR}/../shared/data)

function(deroa_add_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    DEROA_TEST_DATA="${DEROA_TEST_DATA}"
    DEROA_SAMPLES="${DEROA_SAMPLES}"
    DEROA_SHARED_DATA="${DEROA_SHARED_DATA}"
    DEROA_BINARY="$<TARGET_FILE:deroa>")
  deroa_target_defaults(${name})
  # A hang fails its test after 5 minutes instead of stalling the whole CI run.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(geometry)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mapbuild/CMakeLists.txt)
  add_subdirectory(mapbuild)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/planner/CMakeLists.txt)
  add_subdirectory(planner)
endif()
foreach(suite export feedback experiment terrain pictures badinput)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
