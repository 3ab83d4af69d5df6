// SPDX-License-Identifier: MIT
#pragma once

#include "deroa/mapbuild/bundle.hpp"
#include "deroa/planner/mission_result.hpp"

namespace deroa::cli {

/// What the planner reads of a map bundle: the prior, the obstacle mask and polygons.
planner::PlanningMap planningMap(const mapbuild::MapBundle& bundle);

}  // namespace deroa::cli
