// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/preview.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "deroa/geometry/error.hpp"

namespace deroa::mapbuild {

namespace {

constexpr int kTargetLongSide = 900;  // [px]
constexpr int kMargin = 10;
constexpr int kTitleHeight = 34;
constexpr int kBarWidth = 90;

// YlOrRd-like ramp: light yellow (p = 0) to dark red (p = 1), BGR.
cv::Vec3b rampColor(double p) {
  static const double stops[][4] = {{0.00, 204, 255, 255},
                                    {0.25, 118, 217, 254},
                                    {0.50, 60, 141, 253},
                                    {0.75, 28, 26, 227},
                                    {1.00, 38, 0, 128}};
  p = std::clamp(p, 0.0, 1.0);
  for (int i = 0; i < 4; ++i) {
    if (p <= stops[i + 1][0]) {
      const double t = (p - stops[i][0]) / (stops[i + 1][0] - stops[i][0]);
      cv::Vec3b c;
      for (int k = 0; k < 3; ++k) {
        c[k] =
            cv::saturate_cast<uchar>(stops[i][k + 1] + t * (stops[i + 1][k + 1] - stops[i][k + 1]));
      }
      return c;
    }
  }
  return {38, 0, 128};
}

}  // namespace

cv::Point MapPicture::toPixel(const geometry::GridSpec& spec, const Eigen::Vector2d& world) const {
  const Eigen::Vector2d g = geometry::worldToGrid(spec, world);
  return {static_cast<int>(std::lround(offset.x + g.x() * scale)),
          static_cast<int>(std::lround(offset.y + g.y() * scale))};
}

MapPicture renderProbability(const geometry::Raster<float>& p,
                             const geometry::Raster<float>& obstacle, const std::string& title) {
  const int long_side = std::max(p.rows(), p.cols());
  MapPicture pic;
  pic.scale = std::max(0.125, std::floor(kTargetLongSide / static_cast<double>(long_side) * 8) / 8);
  if (pic.scale >= 1.0) pic.scale = std::floor(pic.scale);
  const int w = std::max(1, static_cast<int>(std::lround(p.cols() * pic.scale)));
  const int h = std::max(1, static_cast<int>(std::lround(p.rows() * pic.scale)));
  pic.offset = {static_cast<double>(kMargin), static_cast<double>(kTitleHeight)};

  // Colour at the coarser of cell and picture resolution: huge grids are averaged down first.
  cv::Mat_<float> prob = p.mat(), blocked = obstacle.mat();
  if (pic.scale < 1.0) {
    cv::resize(p.mat(), prob, cv::Size(w, h), 0, 0, cv::INTER_AREA);
    cv::resize(obstacle.mat(), blocked, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  }
  cv::Vec3b lut[256];
  for (int k = 0; k < 256; ++k) lut[k] = rampColor(k / 255.0);
  cv::Mat cells(prob.rows, prob.cols, CV_8UC3);
  for (int r = 0; r < prob.rows; ++r) {
    for (int c = 0; c < prob.cols; ++c) {
      const int k = static_cast<int>(std::lround(std::clamp(prob(r, c), 0.0f, 1.0f) * 255.0f));
      cells.at<cv::Vec3b>(r, c) = blocked(r, c) >= 0.5f ? cv::Vec3b(128, 128, 128) : lut[k];
    }
  }
  cv::Mat map_img;
  cv::resize(cells, map_img, cv::Size(w, h), 0, 0, cv::INTER_NEAREST);

  pic.image = cv::Mat(h + kTitleHeight + kMargin, w + kMargin + kBarWidth, CV_8UC3,
                      cv::Scalar(255, 255, 255));
  map_img.copyTo(pic.image(cv::Rect(kMargin, kTitleHeight, w, h)));
  cv::putText(pic.image, title, {kMargin, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1,
              cv::LINE_AA);

  // Colour bar with ticks; the high-probability threshold 0.6 marked.
  const int bx = kMargin + w + 14;
  const int bar_h = std::max(60, std::min(h, 400));
  for (int y = 0; y < bar_h; ++y) {
    const cv::Vec3b c = rampColor(1.0 - static_cast<double>(y) / (bar_h - 1));
    cv::line(pic.image, {bx, kTitleHeight + y}, {bx + 16, kTitleHeight + y},
             cv::Scalar(c[0], c[1], c[2]));
  }
  cv::rectangle(pic.image, {bx, kTitleHeight}, {bx + 16, kTitleHeight + bar_h - 1}, {0, 0, 0});
  for (int k = 0; k <= 5; ++k) {
    const double v = k / 5.0;
    const int y = kTitleHeight + static_cast<int>(std::lround((1.0 - v) * (bar_h - 1)));
    cv::line(pic.image, {bx + 16, y}, {bx + 20, y}, {0, 0, 0});
    cv::putText(pic.image, cv::format("%.1f", v), {bx + 23, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                {0, 0, 0}, 1, cv::LINE_AA);
  }
  const int y06 = kTitleHeight + static_cast<int>(std::lround(0.4 * (bar_h - 1)));
  cv::line(pic.image, {bx - 3, y06}, {bx + 19, y06}, {255, 0, 0}, 2);
  cv::putText(pic.image, "p", {bx + 2, kTitleHeight + bar_h + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              {0, 0, 0}, 1, cv::LINE_AA);
  return pic;
}

namespace {

// The part of the picture the grid covers: marks are drawn clipped to it.
cv::Rect mapArea(const MapPicture& pic, const geometry::GridSpec& spec) {
  return {kMargin, kTitleHeight, static_cast<int>(std::lround(spec.cols * pic.scale)),
          static_cast<int>(std::lround(spec.rows * pic.scale))};
}

}  // namespace

void drawLines(MapPicture& pic, const geometry::GridSpec& spec, const std::vector<Polyline>& lines,
               const cv::Scalar& bgr, int thickness) {
  const cv::Rect clip = mapArea(pic, spec);
  cv::Mat roi = pic.image(clip);
  for (const auto& line : lines) {
    std::vector<cv::Point> pts;
    for (const auto& v : line) pts.push_back(pic.toPixel(spec, v) - clip.tl());
    cv::polylines(roi, pts, false, bgr, thickness, cv::LINE_AA);
  }
}

void drawPolygons(MapPicture& pic, const geometry::GridSpec& spec,
                  const std::vector<geometry::Polygon>& polygons, const cv::Scalar& bgr) {
  std::vector<Polyline> rings;
  for (const auto& p : polygons) {
    auto closed = [](const geometry::Ring& r) {
      Polyline l(r.begin(), r.end());
      if (!l.empty()) l.push_back(l.front());
      return l;
    };
    rings.push_back(closed(p.outer));
    for (const auto& h : p.holes) rings.push_back(closed(h));
  }
  drawLines(pic, spec, rings, bgr, 2);
}

std::vector<unsigned char> encodePng(const cv::Mat& image) {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) throw Error("cannot encode a PNG image");
  return png;
}

std::vector<unsigned char> previewPng(const geometry::LayeredGrid& layers,
                                      const PreviewMarks& marks,
                                      const std::vector<geometry::Polygon>& obstacles,
                                      const std::string& title) {
  const geometry::GridSpec& spec = layers.spec();
  MapPicture pic = renderProbability(layers.at("prior"), layers.at("obstacle"), title);
  drawLines(pic, spec, marks.roads, {110, 60, 30}, 1);
  const cv::Scalar history_colour(160, 30, 150);  // purple: apart from roads and the red scale
  drawLines(pic, spec, marks.history_tracks, history_colour, 1);
  const cv::Rect clip = mapArea(pic, spec);
  cv::Mat map = pic.image(clip);
  for (const auto& p : marks.history_points) {
    cv::circle(map, pic.toPixel(spec, p) - clip.tl(), 3, history_colour, cv::FILLED, cv::LINE_AA);
  }
  drawPolygons(pic, spec, obstacles, {0, 0, 0});
  if (marks.last_known) {
    const cv::Point centre = pic.toPixel(spec, *marks.last_known) - clip.tl();
    const cv::Scalar ring_colour(40, 40, 40), lkp_colour(255, 90, 0);  // grey; blue
    for (const auto& [share, radius_m] : marks.rings) {
      const int r = static_cast<int>(std::lround(radius_m / spec.cell_size * pic.scale));
      cv::circle(map, centre, r, ring_colour, 1, cv::LINE_AA);
      const cv::Point label =
          centre + cv::Point(static_cast<int>(r * 0.7071) + 2, -static_cast<int>(r * 0.7071) - 2);
      cv::putText(map, cv::format("%.0f%%", 100.0 * share), label, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  ring_colour, 1, cv::LINE_AA);
    }
    cv::drawMarker(map, centre, lkp_colour, cv::MARKER_CROSS, 14, 2, cv::LINE_AA);
    cv::putText(map, "LKP", centre + cv::Point(8, 14), cv::FONT_HERSHEY_SIMPLEX, 0.45, lkp_colour,
                1, cv::LINE_AA);
  }
  return encodePng(pic.image);
}

}  // namespace deroa::mapbuild
