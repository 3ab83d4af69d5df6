// SPDX-License-Identifier: MIT
#include "deroa/geometry/grid_spec.hpp"

#include <cmath>

namespace deroa::geometry {

bool operator==(const GridSpec& a, const GridSpec& b) {
  return a.origin == b.origin && a.cell_size == b.cell_size && a.rows == b.rows &&
         a.cols == b.cols && a.crs_wkt == b.crs_wkt;
}

Eigen::Vector2d worldToGrid(const GridSpec& spec, const Eigen::Vector2d& world) {
  return {(world.x() - spec.origin.x()) / spec.cell_size,
          (spec.origin.y() - world.y()) / spec.cell_size};
}

Cell cellAtNoBounds(const GridSpec& spec, const Eigen::Vector2d& world) {
  const Eigen::Vector2d g = worldToGrid(spec, world);
  return {static_cast<int>(std::floor(g.y())), static_cast<int>(std::floor(g.x()))};
}

std::optional<Cell> cellAt(const GridSpec& spec, const Eigen::Vector2d& world) {
  const Eigen::Vector2d g = worldToGrid(spec, world);
  if (!(g.x() >= 0.0 && g.y() >= 0.0 && g.x() < spec.cols && g.y() < spec.rows)) {
    return std::nullopt;
  }
  const Cell c{static_cast<int>(g.y()), static_cast<int>(g.x())};
  if (!spec.contains(c)) return std::nullopt;  // rounding at the far edge
  return c;
}

GridSpec grownBy(const GridSpec& spec, int margin) {
  GridSpec grown = spec;
  grown.origin += Eigen::Vector2d(-margin * spec.cell_size, margin * spec.cell_size);
  grown.rows += 2 * margin;
  grown.cols += 2 * margin;
  return grown;
}

}  // namespace deroa::geometry
