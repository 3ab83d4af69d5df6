// SPDX-License-Identifier: MIT
#include "render_paths.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "deroa/export/palette.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/mapbuild/preview.hpp"
#include "deroa/planner/metrics.hpp"

namespace deroa::cli {

cv::Scalar uavColor(int id) {
  const exporter::Rgb c = exporter::uavColour(id);
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

namespace {

// The track index where terrain hides most of the UAV's footprint (about 200 samples).
std::size_t mostHiddenStep(const planner::PlanningMap& map, const planner::FootprintTables& tables,
                           const planner::UavResult& uav) {
  std::size_t best = 0;
  int best_hidden = -1;
  for (std::size_t k = 0; k < uav.track.size();
       k += std::max<std::size_t>(1, uav.track.size() / 200)) {
    const auto& p = uav.track[k];
    const int all =
        static_cast<int>(planner::frameCells(tables, map.obstacle, p.cell, p.heading).size());
    const int seen = static_cast<int>(
        planner::frameCells(tables, map.obstacle, p.cell, p.heading, map.line_of_sight.get())
            .size());
    if (all - seen > best_hidden) {
      best_hidden = all - seen;
      best = k;
    }
  }
  return best;
}

// Terrain occlusion at a glance: one footprint of the chosen UAV, visible cells tinted green and
// hidden ones dark purple, with an enlarged inset and a one-line legend.
std::vector<mapbuild::LegendEntry> drawFootprintVisibility(mapbuild::MapPicture& pic,
                                                           const planner::PlanningMap& map,
                                                           const planner::MissionResult& result,
                                                           const VisibilityView& view) {
  if (!map.line_of_sight || !result.metrics.occlusion_modelled) return {};
  const auto found = std::find_if(result.uavs.begin(), result.uavs.end(),
                                  [&](const planner::UavResult& u) { return u.id == view.uav_id; });
  if (found == result.uavs.end()) {
    throw InputError("--show-visibility", "UAV " + std::to_string(view.uav_id) +
                                              " does not exist: the mission has UAVs 1 to " +
                                              std::to_string(result.uavs.size()));
  }
  const planner::UavResult& uav = *found;
  if (uav.track.empty()) return {};
  if (view.step && *view.step >= uav.track.size()) {
    throw InputError("--show-visibility", "UAV " + std::to_string(uav.id) +
                                              " has track steps 0 to " +
                                              std::to_string(uav.track.size() - 1) + ", not " +
                                              std::to_string(*view.step));
  }
  const auto& spec = map.prior.spec();
  const planner::FootprintTables tables(result.footprint, spec.cell_size);
  const auto& p = uav.track[view.step ? *view.step : mostHiddenStep(map, tables, uav)];
  cv::Mat overlay = pic.image.clone();
  int visible = 0;
  int hidden = 0;
  for (const int i : planner::frameCells(tables, map.obstacle, p.cell, p.heading)) {
    const geometry::Cell c{i / spec.cols, i % spec.cols};
    const bool v = map.line_of_sight->visible(p.cell, c);
    (v ? visible : hidden) += 1;
    const Eigen::Vector2d centre = geometry::cellCenter(spec, c);
    const Eigen::Vector2d half(0.5 * spec.cell_size, -0.5 * spec.cell_size);
    cv::rectangle(overlay, pic.toPixel(spec, centre - half), pic.toPixel(spec, centre + half),
                  v ? cv::Scalar(80, 200, 60) : cv::Scalar(110, 30, 90), cv::FILLED);
  }
  cv::addWeighted(overlay, 0.6, pic.image, 0.4, 0.0, pic.image);
  // An enlarged inset (top-left) so that small footprints read at a glance too.
  int reach = 0;
  for (const auto& o : tables.footprint(p.heading))
    reach = std::max({reach, std::abs(o.drow), std::abs(o.dcol)});
  const int side = 2 * reach + 1;
  const int px = std::max(4, std::min(24, 160 / side));
  const cv::Point corner(static_cast<int>(pic.offset.x) + 6, static_cast<int>(pic.offset.y) + 6);
  const cv::Rect frame(corner, cv::Size(side * px, side * px));
  if (frame.br().x < pic.image.cols && frame.br().y < pic.image.rows) {
    cv::rectangle(pic.image, frame, {255, 255, 255}, cv::FILLED);
    for (const auto& o : tables.footprint(p.heading)) {
      const geometry::Cell c{p.cell.row + o.drow, p.cell.col + o.dcol};
      if (!spec.contains(c) || map.obstacle(c) != 0) continue;
      const bool v = map.line_of_sight->visible(p.cell, c);
      const cv::Point tl = corner + cv::Point((o.dcol + reach) * px, (o.drow + reach) * px);
      cv::rectangle(pic.image, cv::Rect(tl, cv::Size(px - 1, px - 1)),
                    v ? cv::Scalar(80, 200, 60) : cv::Scalar(110, 30, 90), cv::FILLED);
    }
    const cv::Point mid = corner + cv::Point(reach * px + px / 2, reach * px + px / 2);
    cv::circle(pic.image, mid, std::max(2, px / 4), uavColor(uav.id), cv::FILLED, cv::LINE_AA);
    cv::rectangle(pic.image, frame, {40, 40, 40}, 1);
  }
  const std::string at = "UAV " + std::to_string(uav.id) + " at minute " +
                         geometry::formatNumber(std::round(p.time_s / 6.0) / 10.0);
  return {
      mapbuild::boxEntry("footprint of " + at + ": " + std::to_string(visible) + " cells visible",
                         {80, 200, 60}),
      mapbuild::boxEntry(std::to_string(hidden) + " hidden by terrain", {110, 30, 90})};
}

// How the paths of a mixed fleet's groups tell apart (the UAVs by colour).
mapbuild::LineStyle groupLineStyle(int group) {
  return static_cast<mapbuild::LineStyle>(group % 3);
}

// A home base: a small house-like triangle, black on white so it reads on every colour.
void drawHome(cv::Mat& image, cv::Point at) {
  const std::vector<cv::Point> triangle = {at + cv::Point(0, -7), at + cv::Point(6, 4),
                                           at + cv::Point(-6, 4)};
  cv::fillConvexPoly(image, triangle, {255, 255, 255}, cv::LINE_AA);
  cv::polylines(image, triangle, true, {0, 0, 0}, 2, cv::LINE_AA);
}

// A time mark every `interval_s` along a track: a white dot ringed in the UAV's colour, the
// minute beside it when `labelled`.
void drawTimeMarks(mapbuild::MapPicture& pic, const geometry::GridSpec& spec,
                   const planner::UavResult& uav, double interval_s, bool labelled) {
  const cv::Scalar color = uavColor(uav.id);
  std::size_t k = 1;
  for (double t = interval_s; k < uav.track.size(); t += interval_s) {
    while (k < uav.track.size() && uav.track[k].time_s < t) ++k;
    if (k >= uav.track.size()) break;
    const planner::TrackPoint& a = uav.track[k - 1];
    const planner::TrackPoint& b = uav.track[k];
    const double f = b.time_s > a.time_s ? (t - a.time_s) / (b.time_s - a.time_s) : 1.0;
    const cv::Point at = pic.toPixel(spec, a.xy + f * (b.xy - a.xy));
    cv::circle(pic.image, at, 4, {255, 255, 255}, cv::FILLED, cv::LINE_AA);
    cv::circle(pic.image, at, 4, color, 1, cv::LINE_AA);
    if (labelled) {
      const std::string minute = geometry::formatNumber(t / 60.0);
      cv::putText(pic.image, minute, at + cv::Point(6, -4), cv::FONT_HERSHEY_SIMPLEX, 0.38,
                  {255, 255, 255}, 3, cv::LINE_AA);
      cv::putText(pic.image, minute, at + cv::Point(6, -4), cv::FONT_HERSHEY_SIMPLEX, 0.38, color,
                  1, cv::LINE_AA);
    }
  }
}

// The time between marks: a round number of minutes giving at most 8 marks per mission.
double timeMarkInterval(double duration_s) {
  for (const double minutes : {1.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 60.0, 120.0}) {
    if (duration_s / (60.0 * minutes) <= 8.0) return 60.0 * minutes;
  }
  return 240.0 * 60.0;
}

void drawFaultyMark(cv::Mat& image, cv::Point at) {
  cv::line(image, at - cv::Point(7, 7), at + cv::Point(7, 7), {0, 0, 255}, 2, cv::LINE_AA);
  cv::line(image, at + cv::Point(-7, 7), at + cv::Point(7, -7), {0, 0, 255}, 2, cv::LINE_AA);
}

cv::Point middle(const cv::Rect& r) {
  return (r.tl() + r.br()) / 2;
}

// Every UAV's colour (and its group's line style), then the marks, groups and map symbols.
std::vector<mapbuild::LegendEntry> pathsLegend(const planner::PlanningMap& map,
                                               const planner::MissionResult& result,
                                               double interval_s) {
  const bool groups = !result.config.groups.empty();
  std::vector<mapbuild::LegendEntry> legend;
  for (const auto& uav : result.uavs) {
    const cv::Scalar color = uavColor(uav.id);
    const mapbuild::LineStyle style =
        groups ? groupLineStyle(uav.group) : mapbuild::LineStyle::Solid;
    legend.push_back(
        {"UAV " + std::to_string(uav.id), [color, style](cv::Mat& image, const cv::Rect& r) {
           const int y = r.y + r.height / 2;
           mapbuild::drawStyledLine(image, {{r.x, y}, {r.br().x, y}}, color, 2, style);
         }});
  }
  legend.push_back({"start", [](cv::Mat& image, const cv::Rect& r) {
                      cv::circle(image, middle(r), 6, {60, 60, 60}, 2, cv::LINE_AA);
                    }});
  legend.push_back({"end", [](cv::Mat& image, const cv::Rect& r) {
                      cv::rectangle(image, middle(r) - cv::Point(5, 5), middle(r) + cv::Point(5, 5),
                                    {60, 60, 60}, 2, cv::LINE_AA);
                    }});
  if (result.metrics.faulty_count > 0) {
    legend.push_back({"faulty: where the UAV failed",
                      [](cv::Mat& image, const cv::Rect& r) { drawFaultyMark(image, middle(r)); }});
  }
  legend.push_back({"every " + geometry::formatNumber(interval_s / 60.0) + " min of flight",
                    [](cv::Mat& image, const cv::Rect& r) {
                      cv::circle(image, middle(r), 4, {60, 60, 60}, 1, cv::LINE_AA);
                    }});
  for (std::size_t i = 0; i < result.config.groups.size(); ++i) {
    const planner::VehicleGroup& g = result.config.groups[i];
    const mapbuild::LineStyle style = groupLineStyle(static_cast<int>(i));
    legend.push_back(
        {g.name + " (" + planner::vehicleTypeName(g.vehicle) + ")",
         [style](cv::Mat& image, const cv::Rect& r) {
           const int y = r.y + r.height / 2;
           mapbuild::drawStyledLine(image, {{r.x, y}, {r.br().x, y}}, {60, 60, 60}, 2, style);
         }});
  }
  if (groups) {
    legend.push_back({"home base", [](cv::Mat& image, const cv::Rect& r) {
                        drawHome(image, middle(r) + cv::Point(0, 2));
                      }});
  }
  legend.push_back(mapbuild::boxEntry("obstacle cells (not entered)", {128, 128, 128}));
  if (!map.obstacles.empty()) legend.push_back(mapbuild::lineEntry("no-fly zones", {0, 0, 0}, 2));
  legend.push_back(mapbuild::searchAreaEntry(!map.search_area.empty()));
  return legend;
}

}  // namespace

std::vector<unsigned char> renderPathsPng(const planner::PlanningMap& map,
                                          const planner::MissionResult& result,
                                          const std::string& title, const VisibilityView& view) {
  return mapbuild::encodePng(pathsPicture(map, result, title, view).image);
}

mapbuild::MapPicture pathsPicture(const planner::PlanningMap& map,
                                  const planner::MissionResult& result, const std::string& title,
                                  const VisibilityView& view) {
  const auto& spec = map.prior.spec();
  geometry::Raster<float> obstacle(spec);
  map.obstacle.mat().convertTo(obstacle.mat(), CV_32F);
  mapbuild::MapPicture pic = mapbuild::renderProbability(map.prior, obstacle, title, "p",
                                                         result.config.high_probability_threshold);
  mapbuild::drawPolygons(pic, spec, map.obstacles, {0, 0, 0});
  mapbuild::drawSearchArea(pic, spec, map.search_area);
  const std::vector<mapbuild::LegendEntry> visibility =
      drawFootprintVisibility(pic, map, result, view);
  const int thick = pic.scale >= 4 ? 2 : 1;
  const bool groups = !result.config.groups.empty();
  const double interval_s = timeMarkInterval(result.duration_s);
  for (const auto& uav : result.uavs) {
    if (uav.track.empty()) continue;
    mapbuild::Polyline line;
    for (const auto& p : uav.track) line.push_back(p.xy);
    const cv::Scalar color = uavColor(uav.id);
    if (groups) {
      std::vector<cv::Point> pixels;
      for (const auto& v : line) pixels.push_back(pic.toPixel(spec, v));
      // Dashes and dots need the width to show.
      mapbuild::drawStyledLine(pic.image, pixels, color, 2, groupLineStyle(uav.group));
    } else {
      mapbuild::drawLines(pic, spec, {line}, color, thick);
    }
    drawTimeMarks(pic, spec, uav, interval_s, result.uavs.size() <= 12);
    const cv::Point start = pic.toPixel(spec, line.front());
    const cv::Point end = pic.toPixel(spec, line.back());
    cv::circle(pic.image, start, 6, color, 2, cv::LINE_AA);
    cv::rectangle(pic.image, end - cv::Point(5, 5), end + cv::Point(5, 5), color, 2, cv::LINE_AA);
    cv::putText(pic.image, std::to_string(uav.id), start + cv::Point(7, -7),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, color, 1, cv::LINE_AA);
    if (uav.status == planner::UavStatus::Faulty) {
      drawFaultyMark(pic.image, end);
      // Left of the mark when it would run off the map; a white halo keeps the red label
      // readable on the dark-red high-probability cells.
      int baseline = 0;
      const cv::Size size = cv::getTextSize("Faulty", cv::FONT_HERSHEY_SIMPLEX, 0.5, 1, &baseline);
      cv::Point at = end + cv::Point(9, 4);
      if (at.x + size.width > pic.toPixel(spec, {spec.maxX(), spec.maxY()}).x) {
        at.x = end.x - 9 - size.width;
      }
      cv::putText(pic.image, "Faulty", at, cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 3,
                  cv::LINE_AA);
      cv::putText(pic.image, "Faulty", at, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 255}, 1,
                  cv::LINE_AA);
    }
  }
  if (groups) {
    for (const auto& uav : result.uavs) {  // the take-off cells at the start, where they return
      if (!uav.track.empty() && uav.track.front().time_s == 0.0) {
        drawHome(pic.image, pic.toPixel(spec, uav.track.front().xy));
      }
    }
  }
  std::vector<mapbuild::LegendEntry> legend = pathsLegend(map, result, interval_s);
  legend.insert(legend.end(), visibility.begin(), visibility.end());
  mapbuild::drawLegend(pic, legend);
  return pic;
}

std::vector<unsigned char> renderPosteriorPng(const planner::PlanningMap& map,
                                              const planner::MissionResult& result,
                                              const std::string& title) {
  const auto& spec = map.prior.spec();
  geometry::Raster<float> obstacle(spec);
  map.obstacle.mat().convertTo(obstacle.mat(), CV_32F);
  mapbuild::MapPicture pic = mapbuild::renderProbability(
      result.posterior, obstacle, title, "posterior p", result.config.high_probability_threshold);
  mapbuild::drawPolygons(pic, spec, map.obstacles, {0, 0, 0});
  mapbuild::drawSearchArea(pic, spec, map.search_area);
  for (const auto& uav : result.uavs) {
    mapbuild::Polyline line;
    for (const auto& p : uav.track) line.push_back(p.xy);
    mapbuild::drawLines(pic, spec, {line}, uavColor(uav.id), 1);
  }
  std::vector<mapbuild::LegendEntry> legend{
      mapbuild::lineEntry("tracks flown (UAV colours as in paths.png)", {60, 60, 60}, 1),
      mapbuild::boxEntry("obstacle cells (not entered)", {128, 128, 128})};
  if (!map.obstacles.empty()) legend.push_back(mapbuild::lineEntry("no-fly zones", {0, 0, 0}, 2));
  legend.push_back(mapbuild::searchAreaEntry(!map.search_area.empty()));
  mapbuild::drawLegend(pic, legend);
  return mapbuild::encodePng(pic.image);
}

}  // namespace deroa::cli
