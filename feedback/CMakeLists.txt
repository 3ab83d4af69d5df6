add_library(deroa_feedback
  src/flight_history.cpp
  src/flight_log_geojson.cpp
  src/flown_tracks.cpp
  src/live_events.cpp
  src/log_input.cpp
  src/mission_history.cpp
  src/reports.cpp
)
add_library(deroa::feedback ALIAS deroa_feedback)
target_include_directories(deroa_feedback PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# GDAL/OGR reads the GPX, GeoJSON and CSV logs; its types stay in src/.
target_link_libraries(deroa_feedback
  PUBLIC deroa::planner deroa::geometry
  PRIVATE GDAL::GDAL)
deroa_target_defaults(deroa_feedback)
