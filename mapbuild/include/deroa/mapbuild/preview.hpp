// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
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

/// One entry of a map picture's legend: a label and what draws its sample into a small box.
struct LegendEntry {
  std::string label;
  std::function<void(cv::Mat& image, const cv::Rect& sample)> draw;
};

/// A probability map as a picture a crew can be briefed from (like Figure 2 of the paper, with
/// the furniture of a map): light yellow (p = 0) to dark red (p = 1), obstacle cells grey, a
/// colour bar with the high-probability threshold marked, a title, coordinate ticks in the map
/// CRS (bottom, left) and in WGS 84 latitude/longitude (top, right), a scale bar, a north arrow
/// (true north at the map centre; grid north when the map has no CRS) and a note naming the
/// CRS. `scale` is chosen so the long side is about 900 px (never below 1/8 px per cell for
/// huge grids). What the furniture drew is recorded, so tests can check it against the grid.
struct MapPicture {
  cv::Mat image;       ///< CV_8UC3, BGR
  double scale = 1.0;  ///< pixels per cell
  cv::Point2d offset;  ///< picture position of the grid's top-left corner [px]
  cv::Point toPixel(const geometry::GridSpec& spec, const Eigen::Vector2d& world) const;

  /// A tick on an edge: the coordinate it marks and its pixel along the edge (x for the
  /// bottom/top edges, y for the left/right ones).
  struct Tick {
    enum class Axis { X, Y, Lon, Lat } axis = Axis::X;
    double value = 0.0;  ///< [m] in the map CRS, or [deg]
    int pixel = 0;
  };
  std::vector<Tick> ticks;
  struct ScaleBar {
    double metres = 0.0;  ///< the length the bar stands for
    cv::Rect bar;         ///< its pixels (width = metres / metres per pixel)
  } scale_bar;
  struct NorthArrow {
    cv::Point tail, tip;      ///< [px]
    double grid_angle_deg{};  ///< clockwise from grid north (the meridian convergence)
    bool true_north = false;  ///< false: grid north (no CRS to find true north with)
  } north;
  /// The legend's entries and the box each sample was drawn in (drawLegend).
  std::vector<std::pair<std::string, cv::Rect>> legend;
  int footer_bottom = 0;  ///< the first picture row below the furniture [px]
};

/// `colour_label` names the mapped quantity under the colour bar ("p"); `threshold` is marked on
/// the bar (mission.yaml's high_probability_threshold; 0.6 as in the paper).
MapPicture renderProbability(const geometry::Raster<float>& p,
                             const geometry::Raster<float>& obstacle, const std::string& title,
                             const std::string& colour_label = "p", double threshold = 0.6);

/// Draws the legend in rows under the map, growing the picture downwards as needed.
void drawLegend(MapPicture& picture, const std::vector<LegendEntry>& entries);

/// The usual samples: a line, a filled box, and text written over nothing.
LegendEntry lineEntry(const std::string& label, const cv::Scalar& bgr, int thickness);
LegendEntry boxEntry(const std::string& label, const cv::Scalar& bgr);

/// Draws polylines (grid CRS) in one colour.
void drawLines(MapPicture& picture, const geometry::GridSpec& spec,
               const std::vector<Polyline>& lines, const cv::Scalar& bgr, int thickness);

/// Outlines polygons (grid CRS).
void drawPolygons(MapPicture& picture, const geometry::GridSpec& spec,
                  const std::vector<geometry::Polygon>& polygons, const cv::Scalar& bgr);

/// A round step (1, 2 or 5 × 10^k) giving about `count` intervals over `range` (ticks of maps and
/// plots), and the multiples of `step` in [lo, hi].
double roundStep(double range, double count);
std::vector<double> multiplesIn(double lo, double hi, double step);

/// Line styles beside colour: OpenCV draws no dashes, so a polyline is cut into pieces, the
/// pattern running on over corners.
enum class LineStyle { Solid, Dashed, Dotted };
void drawStyledLine(cv::Mat& image, const std::vector<cv::Point>& pixels, const cv::Scalar& bgr,
                    int thickness, LineStyle style);

/// Outlines the search area's polygons (dashed blue; holes too).
void drawSearchArea(MapPicture& picture, const geometry::GridSpec& spec,
                    const std::vector<geometry::Polygon>& polygons);
/// Its legend entry; without polygons, the map's frame is the search area.
LegendEntry searchAreaEntry(bool polygons);

/// What the bundle preview draws over the prior (grid CRS).
struct PreviewMarks {
  std::vector<Polyline> roads;
  std::vector<Polyline> history_tracks;         ///< past trajectories (history layers)
  std::vector<Eigen::Vector2d> history_points;  ///< past sightings
  std::optional<Eigen::Vector2d> last_known;    ///< the last known position
  /// Its distance rings: (share of subjects found within, radius [m]).
  std::vector<std::pair<double, double>> rings;
  std::vector<geometry::Polygon> search_area;  ///< empty: the whole map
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
