// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "deroa/geometry/polygon.hpp"
#include "deroa/planner/mission_result.hpp"

namespace deroa::cli {

/// paths.png: the prior with each UAV's track in its own colour (start ○, end □), faulty UAVs
/// crossed and labelled "Faulty" where they failed, like the paper's Figures 3–5. PNG bytes.
std::vector<unsigned char> renderPathsPng(const planner::PlanningMap& map,
                                          const planner::MissionResult& result,
                                          const std::string& title);

/// The colour of UAV `id` (1-based) in paths.png, BGR.
cv::Scalar uavColor(int id);

}  // namespace deroa::cli
