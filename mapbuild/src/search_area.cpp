// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/search_area.hpp"

#include <algorithm>
#include <cmath>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"

namespace deroa::mapbuild {

geometry::Raster<float> searchAreaBand(const geometry::GridSpec& spec,
                                       const std::vector<geometry::Polygon>& polygons,
                                       const std::string& source) {
  if (polygons.empty()) {
    throw InputError(source, cv::format("holds no search-area polygon within the map (x %.0f .. "
                                        "%.0f, y %.0f .. %.0f in the map CRS)",
                                        spec.minX(), spec.maxX(), spec.minY(), spec.maxY()));
  }
  geometry::Raster<float> inside(spec, 0.0f);
  for (const geometry::Polygon& p : polygons) {
    // Only the rows and columns of the polygon's bounding box are tested.
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const Eigen::Vector2d& v : p.outer) {
      x0 = std::min(x0, v.x());
      x1 = std::max(x1, v.x());
      y0 = std::min(y0, v.y());
      y1 = std::max(y1, v.y());
    }
    const int c0 = std::max(0, static_cast<int>(std::floor((x0 - spec.minX()) / spec.cell_size)));
    const int c1 =
        std::min(spec.cols - 1, static_cast<int>(std::floor((x1 - spec.minX()) / spec.cell_size)));
    const int r0 = std::max(0, static_cast<int>(std::floor((spec.maxY() - y1) / spec.cell_size)));
    const int r1 =
        std::min(spec.rows - 1, static_cast<int>(std::floor((spec.maxY() - y0) / spec.cell_size)));
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        if (geometry::covers(p, geometry::cellCenter(spec, {r, c}))) inside(r, c) = 1.0f;
      }
    }
  }
  if (cv::countNonZero(inside.mat()) == 0) {
    throw InputError(source,
                     "the search area covers no cell centre of the map: it lies outside the map "
                     "or is thinner than a cell (" +
                         geometry::formatNumber(spec.cell_size) + " m)");
  }
  return inside;
}

}  // namespace deroa::mapbuild
