// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "deroa/geometry/layered_grid.hpp"
#include "deroa/geometry/polygon.hpp"
#include "deroa/geometry/raster.hpp"
#include "deroa/mapbuild/road_buffer.hpp"

namespace deroa::mapbuild {

/// A probability map as a picture (like Figure 2 of the paper): light yellow (p = 0) to dark
/// red (p = 1), obstacle cells grey, a colour bar with the 0.6 threshold marked, and a title.
/// `pixels_per_cell` is chosen so the long side is about 900 px (never below 1/8 px per cell
/// for huge grids). The returned `scale` converts cell coordinates to picture pixels.
struct MapPicture {
  cv::Mat image;       ///< CV_8UC3, BGR
  double scale = 1.0;  ///< pixels per cell
  cv::Point2d offset;  ///< picture position of the grid's top-left corner [px]
  cv::Point toPixel(const geometry::GridSpec& spec, const Eigen::Vector2d& world) const;
};
MapPicture renderProbability(const geometry::Raster<float>& p,
                             const geometry::Raster<float>& obstacle, const std::string& title);

/// Draws polylines (grid CRS) in one colour.
void drawLines(MapPicture& picture, const geometry::GridSpec& spec,
               const std::vector<Polyline>& lines, const cv::Scalar& bgr, int thickness);

/// Outlines polygons (grid CRS).
void drawPolygons(MapPicture& picture, const geometry::GridSpec& spec,
                  const std::vector<geometry::Polygon>& polygons, const cv::Scalar& bgr);

/// What the bundle preview draws over the prior (grid CRS).
struct PreviewMarks {
  std::vector<Polyline> roads;
  std::vector<Polyline> history_tracks;         ///< past trajectories (history layers)
  std::vector<Eigen::Vector2d> history_points;  ///< past sightings
  std::optional<Eigen::Vector2d> last_known;    ///< the last known position
  /// Its distance rings: (share of subjects found within, radius [m]).
  std::vector<std::pair<double, double>> rings;
};

/// The bundle preview: prior with roads, history, the last known position with its rings and
/// obstacle outlines, PNG-encoded.
std::vector<unsigned char> previewPng(const geometry::LayeredGrid& layers,
                                      const PreviewMarks& marks,
                                      const std::vector<geometry::Polygon>& obstacles,
                                      const std::string& title);

/// PNG bytes of an image; throws deroa::Error on failure.
std::vector<unsigned char> encodePng(const cv::Mat& image);

}  // namespace deroa::mapbuild
