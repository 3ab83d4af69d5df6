// SPDX-License-Identifier: MIT
#include "planning_map.hpp"

namespace deroa::cli {

planner::PlanningMap planningMap(const mapbuild::MapBundle& bundle) {
  planner::PlanningMap map;
  map.prior = bundle.layers.at("prior");
  map.obstacle = geometry::Raster<std::uint8_t>(bundle.layers.spec());
  bundle.layers.at("obstacle").mat().convertTo(map.obstacle.mat(), CV_8U);
  map.obstacles = bundle.obstacles;
  if (bundle.layers.contains(mapbuild::kSearchAreaBand)) {
    // Outside the search area nothing is entered nor counted: obstacles to the planner.
    map.obstacle.mat().setTo(1, bundle.layers.at(mapbuild::kSearchAreaBand).mat() == 0.0f);
    map.search_area = bundle.search_area;
  }
  if (bundle.layers.contains("road_buffer")) map.road_buffer = bundle.layers.at("road_buffer");
  return map;
}

}  // namespace deroa::cli
