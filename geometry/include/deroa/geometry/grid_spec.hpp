// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

namespace deroa::geometry {

/// A cell index. Row 0 is the northern edge, col 0 the western edge (GeoTIFF convention).
struct Cell {
  int row = 0;
  int col = 0;
  friend bool operator==(Cell a, Cell b) { return a.row == b.row && a.col == b.col; }
  friend bool operator!=(Cell a, Cell b) { return !(a == b); }
};

/// The geometry of a north-up grid of square cells in a projected metric CRS.
///
///   origin (x0, y0) = top-left corner of cell (0,0)          x grows east with col
///   +-------+-------+--                                       y falls south with row
///   | (0,0) | (0,1) |       cell (r,c) covers x in [x0 + c·s, x0 + (c+1)·s),
///   +-------+-------+--                   y in (y0 − (r+1)·s, y0 − r·s]
///   | (1,0) | (1,1) |
///
/// The GDAL geotransform is (x0, s, 0, y0, 0, −s).
struct GridSpec {
  Eigen::Vector2d origin{0.0, 0.0};  ///< world x,y of the top-left corner of cell (0,0) [m]
  double cell_size = 0.0;            ///< edge of a square cell [m]
  int rows = 0;
  int cols = 0;
  std::string crs_wkt;  ///< projected metric CRS as WKT

  std::int64_t cellCount() const { return static_cast<std::int64_t>(rows) * cols; }
  bool contains(Cell c) const { return c.row >= 0 && c.row < rows && c.col >= 0 && c.col < cols; }
  double width() const { return cols * cell_size; }   ///< [m]
  double height() const { return rows * cell_size; }  ///< [m]
  double minX() const { return origin.x(); }
  double maxX() const { return origin.x() + width(); }
  double minY() const { return origin.y() - height(); }
  double maxY() const { return origin.y(); }

  friend bool operator==(const GridSpec& a, const GridSpec& b);
  friend bool operator!=(const GridSpec& a, const GridSpec& b) { return !(a == b); }
};

/// World centre of a cell [m, grid CRS]. Defined for any cell, inside the grid or not.
/// Inline: the planner asks for it in its innermost loops.
inline Eigen::Vector2d cellCenter(const GridSpec& spec, Cell c) {
  return {spec.origin.x() + (c.col + 0.5) * spec.cell_size,
          spec.origin.y() - (c.row + 0.5) * spec.cell_size};
}

/// The cell holding a world point, or nullopt when the point lies outside the grid.
std::optional<Cell> cellAt(const GridSpec& spec, const Eigen::Vector2d& world);

/// The cell holding a world point, without a bounds check (may lie outside the grid).
Cell cellAtNoBounds(const GridSpec& spec, const Eigen::Vector2d& world);

/// Continuous cell coordinates: (col, row) as doubles, (0,0) at the top-left corner.
Eigen::Vector2d worldToGrid(const GridSpec& spec, const Eigen::Vector2d& world);

/// A grid grown by `margin` cells on every side (same cell size and CRS).
GridSpec grownBy(const GridSpec& spec, int margin);

}  // namespace deroa::geometry
