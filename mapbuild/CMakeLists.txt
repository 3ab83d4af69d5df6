add_library(deroa_mapbuild
  src/bundle.cpp
  src/config.cpp
  src/dem_checks.cpp
  src/factors.cpp
  src/fusion.cpp
  src/gdal_io.cpp
  src/map_builder.cpp
  src/preview.cpp
  src/prior_import.cpp
  src/road_buffer.cpp
  src/sha256.cpp
  src/synth.cpp
  src/terrain_build.cpp
  src/terrain_config.cpp
)
add_library(deroa::mapbuild ALIAS deroa_mapbuild)
target_include_directories(deroa_mapbuild PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(deroa_mapbuild
  PUBLIC deroa::geometry nlohmann_json::nlohmann_json opencv_core
  PRIVATE GDAL::GDAL OpenSSL::Crypto opencv_imgproc opencv_imgcodecs yaml-cpp)
deroa_target_defaults(deroa_mapbuild)
