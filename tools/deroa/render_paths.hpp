// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include "deroa/geometry/polygon.hpp"
#include "deroa/mapbuild/preview.hpp"
#include "deroa/planner/mission_result.hpp"

namespace deroa::cli {

/// Which UAV position paths.png shows the visible and hidden footprint cells for (terrain
/// occlusion): UAV `uav_id` at track index `step`, or where terrain hides most of its footprint.
struct VisibilityView {
  int uav_id = 1;
  std::optional<std::size_t> step;
};

/// paths.png: the prior with each UAV's track in its own colour (start ○, end □, a mark every
/// few minutes of flight), faulty UAVs crossed and labelled "Faulty" where they failed, like the
/// paper's Figures 3–5, with the map furniture of mapbuild::renderProbability and a legend of
/// every UAV, mark and group. With terrain occlusion modelled, one footprint is tinted
/// visible/hidden, with an enlarged inset. PNG bytes.
/// @throws InputError naming --show-visibility when the view's UAV or step does not exist.
std::vector<unsigned char> renderPathsPng(const planner::PlanningMap& map,
                                          const planner::MissionResult& result,
                                          const std::string& title,
                                          const VisibilityView& view = {});

/// The picture renderPathsPng encodes, with what its furniture and legend drew.
mapbuild::MapPicture pathsPicture(const planner::PlanningMap& map,
                                  const planner::MissionResult& result, const std::string& title,
                                  const VisibilityView& view = {});

/// posterior.png: the map after the mission's Bayes updates (MissionResult::posterior), with the
/// tracks flown thin over it and the same map furniture as paths.png. PNG bytes.
std::vector<unsigned char> renderPosteriorPng(const planner::PlanningMap& map,
                                              const planner::MissionResult& result,
                                              const std::string& title);

/// The colour of UAV `id` (exporter::uavColour) as OpenCV draws it (BGR).
cv::Scalar uavColor(int id);

}  // namespace deroa::cli
