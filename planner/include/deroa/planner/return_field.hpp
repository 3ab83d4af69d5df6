// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <vector>

#include "deroa/geometry/raster.hpp"
#include "deroa/planner/kinematics.hpp"

namespace deroa::planner {

/// How far every cell is from a home cell for a UAV flying the grid's steps (8 neighbours, over
/// enterable cells only, so the way back goes around obstacles, not through them): Dijkstra on
/// the step lengths (1 cell, √2 on a diagonal; every step 1 with StepTime::Uniform, whose steps
/// all take the same time). Return to base reads it: the time home from a cell is its distance
/// × cell_size / speed, and the way home descends it.
class ReturnField {
 public:
  ReturnField(const geometry::Raster<std::uint8_t>& obstacle, geometry::Cell home, StepTime rule);

  geometry::Cell home() const { return home_; }
  /// Distance home in step-length units [cells]; +∞ for an obstacle or an unreachable cell.
  double distance(geometry::Cell c) const;
  /// The heading of the first step home from `c` (down the field; ties: the lower heading);
  /// nullopt at home or where home cannot be reached.
  std::optional<int> headingHome(geometry::Cell c) const;

 private:
  geometry::GridSpec spec_;
  geometry::Cell home_;
  StepTime rule_;
  std::vector<double> distance_;  ///< row-major
};

}  // namespace deroa::planner
