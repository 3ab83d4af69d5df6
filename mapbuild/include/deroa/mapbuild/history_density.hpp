// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "deroa/geometry/grid_spec.hpp"

namespace deroa::mapbuild {

/// A weight laid on the grid for the history kernel density: a point (a == b) or a segment of
/// a track, in the grid CRS [m].
struct HistoryDeposit {
  Eigen::Vector2d a{0.0, 0.0};
  Eigen::Vector2d b{0.0, 0.0};
  double weight = 1.0;
};

/// The weights the deposits leave in the cells of `spec` (CV_64F, rows × cols): a point its
/// weight in the cell holding it, a segment weight · (its length inside the cell / cell size)
/// in every cell it crosses (so a track's weight does not depend on how densely it is sampled).
/// Parts outside the grid are dropped.
cv::Mat depositedWeights(const geometry::GridSpec& spec,
                         const std::vector<HistoryDeposit>& deposits);

/// The weight left after `age_s` seconds with a half-life of `half_life_s`: 2^(−age / half-life).
double decayFactor(double age_s, double half_life_s);

}  // namespace deroa::mapbuild
