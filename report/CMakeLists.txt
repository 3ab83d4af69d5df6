add_library(deroa_report
  src/html.cpp
  src/metrics_section.cpp
  src/mission_report.cpp
  src/report_html.cpp
)
add_library(deroa::report ALIAS deroa_report)
target_include_directories(deroa_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# mapbuild names the CRS (GDAL/OGR stays in its src/).
target_link_libraries(deroa_report
  PUBLIC deroa::export deroa::feedback deroa::planner deroa::geometry
  PRIVATE deroa::mapbuild)
deroa_target_defaults(deroa_report)
