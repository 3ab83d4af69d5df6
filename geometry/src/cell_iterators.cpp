// SPDX-License-Identifier: MIT
#include "deroa/geometry/cell_iterators.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>

namespace deroa::geometry {

std::vector<Cell> cellsOnSegment(const GridSpec& spec, const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b) {
  // Amanatides–Woo traversal in continuous grid coordinates (u = col, v = row).
  const Eigen::Vector2d p = worldToGrid(spec, a);
  const Eigen::Vector2d q = worldToGrid(spec, b);
  int col = static_cast<int>(std::floor(p.x()));
  int row = static_cast<int>(std::floor(p.y()));
  const int end_col = static_cast<int>(std::floor(q.x()));
  const int end_row = static_cast<int>(std::floor(q.y()));
  const double du = q.x() - p.x();
  const double dv = q.y() - p.y();
  const int step_col = du > 0 ? 1 : -1;
  const int step_row = dv > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Parameter t in [0,1] at which the segment crosses the next column / row boundary.
  const double t_delta_col = du != 0 ? std::abs(1.0 / du) : kInf;
  const double t_delta_row = dv != 0 ? std::abs(1.0 / dv) : kInf;
  double t_col = du != 0 ? ((du > 0 ? col + 1 - p.x() : p.x() - col) * t_delta_col) : kInf;
  double t_row = dv != 0 ? ((dv > 0 ? row + 1 - p.y() : p.y() - row) * t_delta_row) : kInf;

  std::vector<Cell> cells;
  cells.reserve(static_cast<std::size_t>(std::abs(end_col - col) + std::abs(end_row - row) + 1));
  cells.push_back({row, col});
  constexpr double kCornerTolerance = 1e-12;
  while (row != end_row || col != end_col) {
    if (std::abs(t_col - t_row) <= kCornerTolerance) {
      // Exactly through a corner: the two side cells meet the segment at that point.
      if (t_col > 1.0) break;
      cells.push_back({row, col + step_col});
      cells.push_back({row + step_row, col});
      col += step_col;
      row += step_row;
      t_col += t_delta_col;
      t_row += t_delta_row;
    } else if (t_col < t_row) {
      if (t_col > 1.0) break;
      col += step_col;
      t_col += t_delta_col;
    } else {
      if (t_row > 1.0) break;
      row += step_row;
      t_row += t_delta_row;
    }
    cells.push_back({row, col});
  }
  return cells;
}

}  // namespace deroa::geometry
