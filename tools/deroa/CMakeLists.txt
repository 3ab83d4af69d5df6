add_library(deroa_cli STATIC
  cli.cpp
  cmd_map.cpp
  cmd_experiment.cpp
  cmd_export.cpp
  cmd_fly.cpp
  cmd_plan.cpp
  cmd_report.cpp
  cmd_update.cpp
  line_plot.cpp
  mission_folder.cpp
  mission_loop.cpp
  mission_plots.cpp
  output_folder.cpp
  planning_map.cpp
  render_paths.cpp
  terrain_visibility.cpp
)
target_include_directories(deroa_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(deroa_cli PUBLIC deroa::mapbuild deroa::planner deroa::export deroa::feedback deroa::report CLI11::CLI11 PRIVATE opencv_imgproc)
deroa_target_defaults(deroa_cli)

add_executable(deroa main.cpp)
target_link_libraries(deroa PRIVATE deroa_cli)
deroa_target_defaults(deroa)
install(TARGETS deroa)
