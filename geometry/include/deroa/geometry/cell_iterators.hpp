// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include <Eigen/Core>

#include "deroa/geometry/grid_spec.hpp"

namespace deroa::geometry {

/// Every cell the segment a→b passes through (a supercover: a cell whose interior the segment
/// touches, plus the cells meeting at a corner it passes exactly through), ordered from a to b.
/// Cells outside the grid are included; callers clip with GridSpec::contains.
std::vector<Cell> cellsOnSegment(const GridSpec& spec, const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b);

}  // namespace deroa::geometry
