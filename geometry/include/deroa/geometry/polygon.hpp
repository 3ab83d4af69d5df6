// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deroa/geometry/raster.hpp"

namespace deroa::geometry {

using Ring = std::vector<Eigen::Vector2d>;  ///< open ring (first vertex not repeated) [m]

/// A polygon with holes in the grid CRS. Exterior counter-clockwise, holes clockwise.
struct Polygon {
  Ring outer;
  std::vector<Ring> holes;
};

/// Checks a polygon is usable: ≥ 3 distinct vertices, non-zero area, simple rings.
/// Returns the polygon with rings oriented (outer CCW, holes CW) and duplicate closing vertices
/// removed. Throws InputError naming `source` otherwise.
Polygon validatedPolygon(Polygon polygon, const std::string& source);

/// The union of the polygons each grown by `distance_m` (Minkowski sum with a circumscribed
/// 32-gon, so the result covers the exact buffer). distance_m = 0 returns the union only.
std::vector<Polygon> bufferedUnion(const std::vector<Polygon>& polygons, double distance_m);

/// Marks every cell whose closed square meets a polygon (interior or boundary): 1, else 0.
Raster<std::uint8_t> rasterizePolygons(const GridSpec& spec, const std::vector<Polygon>& polygons);

/// True when the closed segment a→b meets no polygon (neither interior nor boundary).
bool segmentIsClear(const std::vector<Polygon>& polygons, const Eigen::Vector2d& a,
                    const Eigen::Vector2d& b);

/// Smallest distance from the segment a→b to any polygon [m]; 0 when they meet,
/// +infinity when there are no polygons.
double segmentClearance(const std::vector<Polygon>& polygons, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b);

/// True when `p` lies inside the polygon or on its boundary (not strictly inside a hole).
bool covers(const Polygon& polygon, const Eigen::Vector2d& p);

/// Area of a polygon, holes subtracted [m²].
double area(const Polygon& polygon);

}  // namespace deroa::geometry
