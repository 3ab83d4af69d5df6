add_library(deroa_planner
  src/allocation.cpp
  src/deroa_planner.cpp
  src/dmpc.cpp
  src/experiment_config.cpp
  src/experiment_report.cpp
  src/experiment_runner.cpp
  src/faults.cpp
  src/greedy.cpp
  src/guidance.cpp
  src/lawnmower.cpp
  src/metrics.cpp
  src/memory_budget.cpp
  src/mission_config.cpp
  src/mission_document.cpp
  src/mission_setup.cpp
  src/pattern_planner.cpp
  src/plan_cache.cpp
  src/planner.cpp
  src/planner_registry.cpp
  src/portfolio.cpp
  src/pso.cpp
  src/return_field.cpp
  src/reward.cpp
  src/run_records.cpp
  src/search_patterns.cpp
  src/search_simulation.cpp
  src/sensor.cpp
  src/simplify.cpp
  src/statistics.cpp
  src/trajectory.cpp
  src/visibility.cpp
  src/target_motion.cpp
  src/world_model.cpp
)
add_library(deroa::planner ALIAS deroa_planner)
target_include_directories(deroa_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# nlohmann_json is PUBLIC: the mission document and metrics.json are nlohmann::json.
target_link_libraries(deroa_planner
  PUBLIC deroa::geometry nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp)
deroa_target_defaults(deroa_planner)
