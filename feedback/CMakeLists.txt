add_library(deroa_feedback
  src/flight_history.cpp
  src/mission_history.cpp
)
add_library(deroa::feedback ALIAS deroa_feedback)
target_include_directories(deroa_feedback PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(deroa_feedback PUBLIC deroa::planner deroa::geometry)
deroa_target_defaults(deroa_feedback)
