add_library(deroa_export
  src/altitudes.cpp
  src/csv_format.cpp
  src/format_text.cpp
  src/formats.cpp
  src/geojson_format.cpp
  src/gpx_format.cpp
  src/kml_format.cpp
  src/mission_export.cpp
  src/palette.cpp
  src/plan_format.cpp
  src/wpl_format.cpp
)
add_library(deroa::export ALIAS deroa_export)
target_include_directories(deroa_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(deroa_export PUBLIC deroa::planner deroa::geometry)
deroa_target_defaults(deroa_export)
