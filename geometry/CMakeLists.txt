add_library(deroa_geometry
  src/atomic_file.cpp
  src/base64.cpp
  src/cell_iterators.cpp
  src/crs_transform.cpp
  src/format.cpp
  src/gdal_scope.cpp
  src/geotiff.cpp
  src/iso_time.cpp
  src/grid_spec.cpp
  src/input_file.cpp
  src/layered_grid.cpp
  src/markup.cpp
  src/memory.cpp
  src/polygon.cpp
  src/terrain.cpp
  src/yaml_checks.cpp
  src/yaml_section.cpp
)
add_library(deroa::geometry ALIAS deroa_geometry)
target_include_directories(deroa_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(deroa_geometry
  PUBLIC Eigen3::Eigen opencv_core yaml-cpp
  PRIVATE GDAL::GDAL CGAL::CGAL deroa::octomap)
deroa_target_defaults(deroa_geometry)
if(DEROA_SANITIZE MATCHES "undefined")
  # CGAL's arrangement iterators downcast list nodes to their derived face type (In_place_list),
  # which UBSan's vptr check reports inside CGAL's headers; keep every other check.
  set_source_files_properties(src/polygon.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
endif()
