// SPDX-License-Identifier: MIT
#include "render_paths.hpp"

#include <opencv2/imgproc.hpp>

#include "deroa/mapbuild/preview.hpp"

namespace deroa::cli {

cv::Scalar uavColor(int id) {
  // Tableau-like qualitative palette, distinct on the yellow-red prior ramp.
  static const cv::Scalar palette[] = {
      {180, 119, 31}, {44, 160, 44},  {189, 103, 148}, {0, 0, 0},     {207, 190, 23},
      {194, 119, 227}, {75, 86, 140}, {255, 0, 0},     {34, 189, 188}, {127, 127, 127}};
  return palette[(id - 1) % 10];
}

std::vector<unsigned char> renderPathsPng(const planner::PlanningMap& map,
                                          const planner::MissionResult& result,
                                          const std::string& title) {
  const auto& spec = map.prior.spec();
  geometry::Raster<float> obstacle(spec);
  map.obstacle.mat().convertTo(obstacle.mat(), CV_32F);
  mapbuild::MapPicture pic = mapbuild::renderProbability(map.prior, obstacle, title);
  mapbuild::drawPolygons(pic, spec, map.obstacles, {0, 0, 0});
  const int thick = pic.scale >= 4 ? 2 : 1;
  for (const auto& uav : result.uavs) {
    if (uav.track.empty()) continue;
    mapbuild::Polyline line;
    for (const auto& p : uav.track) line.push_back(p.xy);
    const cv::Scalar color = uavColor(uav.id);
    mapbuild::drawLines(pic, spec, {line}, color, thick);
    const cv::Point start = pic.toPixel(spec, line.front());
    const cv::Point end = pic.toPixel(spec, line.back());
    cv::circle(pic.image, start, 6, color, 2, cv::LINE_AA);
    cv::rectangle(pic.image, end - cv::Point(5, 5), end + cv::Point(5, 5), color, 2, cv::LINE_AA);
    cv::putText(pic.image, std::to_string(uav.id), start + cv::Point(7, -7),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, color, 1, cv::LINE_AA);
    if (uav.status == planner::UavStatus::Faulty) {
      cv::line(pic.image, end - cv::Point(7, 7), end + cv::Point(7, 7), {0, 0, 255}, 2, cv::LINE_AA);
      cv::line(pic.image, end + cv::Point(-7, 7), end + cv::Point(7, -7), {0, 0, 255}, 2, cv::LINE_AA);
      cv::putText(pic.image, "Faulty", end + cv::Point(9, 4), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                  {0, 0, 255}, 1, cv::LINE_AA);
    }
  }
  return mapbuild::encodePng(pic.image);
}

}  // namespace deroa::cli
