// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include "deroa/geometry/polygon.hpp"
#include "deroa/planner/mission_result.hpp"

namespace deroa::cli {

/// Which UAV position paths.png shows the visible and hidden footprint cells for (terrain
/// occlusion): UAV `uav_id` at track index `step`, or where terrain hides most of its footprint.
struct VisibilityView {
  int uav_id = 1;
  std::optional<std::size_t> step;
};

/// paths.png: the prior with each UAV's track in its own colour (start ○, end □), faulty UAVs
/// crossed and labelled "Faulty" where they failed, like the paper's Figures 3–5. With terrain
/// occlusion modelled, one footprint is tinted visible/hidden, with an enlarged inset. PNG bytes.
/// @throws InputError naming --show-visibility when the view's UAV or step does not exist.
std::vector<unsigned char> renderPathsPng(const planner::PlanningMap& map,
                                          const planner::MissionResult& result,
                                          const std::string& title,
                                          const VisibilityView& view = {});

/// The colour of UAV `id` (exporter::uavColour) as OpenCV draws it (BGR).
cv::Scalar uavColor(int id);

}  // namespace deroa::cli
