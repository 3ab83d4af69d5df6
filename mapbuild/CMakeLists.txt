# The lost-person distance table is compiled in, so an installed binary needs no data file;
# editing it re-runs configure. Its text becomes a raw string literal, whose closing delimiter
# must not occur in it.
set(ring_table_yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/lost-person-distances.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ring_table_yaml})
file(READ ${ring_table_yaml} DEROA_RING_TABLE_YAML)
string(FIND "${DEROA_RING_TABLE_YAML}" ")deroa_yaml\"" delimiter_at)
if(NOT delimiter_at EQUAL -1)
  message(FATAL_ERROR "${ring_table_yaml} contains ')deroa_yaml\"', the end of the raw string "
                      "that embeds it; change the delimiter in src/builtin_ring_table.cpp.in")
endif()
configure_file(src/builtin_ring_table.cpp.in builtin_ring_table.cpp @ONLY)

add_library(deroa_mapbuild
  src/bundle.cpp
  src/config.cpp
  src/dem_checks.cpp
  src/distance_rings.cpp
  src/evidence_config.cpp
  src/factors.cpp
  src/fusion.cpp
  src/gdal_io.cpp
  src/history_density.cpp
  src/map_builder.cpp
  src/preview.cpp
  src/prior_import.cpp
  src/road_buffer.cpp
  src/search_area.cpp
  src/sha256.cpp
  src/synth.cpp
  src/terrain_build.cpp
  src/terrain_config.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_ring_table.cpp
)
add_library(deroa::mapbuild ALIAS deroa_mapbuild)
target_include_directories(deroa_mapbuild PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(deroa_mapbuild
  PUBLIC deroa::geometry nlohmann_json::nlohmann_json opencv_core
  PRIVATE GDAL::GDAL OpenSSL::Crypto opencv_imgproc opencv_imgcodecs yaml-cpp Boost::headers)
deroa_target_defaults(deroa_mapbuild)
