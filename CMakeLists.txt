cmake_minimum_required(VERSION 3.22)
project(deroa VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEROA_BUILD_TESTS "Build the GoogleTest suites" ON)
option(DEROA_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(DEROA_WERROR "Treat warnings as errors in deroa's own targets" OFF)
set(DEROA_SANITIZE "" CACHE STRING "Sanitizers for deroa's targets, e.g. address,undefined")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(DeroaOptions)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GDAL REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(CGAL REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(octomap REQUIRED)

# OctoMap 1.9 exports plain variables; wrap them once.
add_library(deroa_octomap INTERFACE)
target_include_directories(deroa_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(deroa_octomap INTERFACE ${OCTOMAP_LIBRARIES})
add_library(deroa::octomap ALIAS deroa_octomap)

add_subdirectory(geometry)
add_subdirectory(mapbuild)
add_subdirectory(planner)
add_subdirectory(tools)

if(DEROA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(DEROA_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()

include(FeatureSummary)
add_feature_info(tests DEROA_BUILD_TESTS "GoogleTest suites run by ctest")
add_feature_info(benchmarks DEROA_BUILD_BENCHMARKS "Google Benchmark programs in tests/bench")
feature_summary(WHAT ENABLED_FEATURES DISABLED_FEATURES)
