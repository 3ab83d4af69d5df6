// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/preview.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "deroa/geometry/crs_transform.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/format.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

namespace deroa::mapbuild {

namespace {

constexpr int kTargetLongSide = 900;     // [px]
constexpr int kTitleHeight = 34;         // the title line
constexpr int kLeft = 86;                // map-CRS y labels
constexpr int kTop = kTitleHeight + 22;  // longitude labels
constexpr int kRightBand = 78;           // latitude labels
constexpr int kBarWidth = 90;            // the colour bar and its labels
constexpr int kBelow = 24;               // map-CRS x labels
constexpr int kFooter = 58;              // scale bar, north arrow, CRS note
constexpr double kFont = 0.42;
const cv::Scalar kInk(30, 30, 30);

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

cv::Size textSize(const std::string& text, double font = kFont) {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font, 1, &baseline);
}

void putText(cv::Mat& image, const std::string& text, cv::Point at, double font = kFont,
             const cv::Scalar& bgr = kInk) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, font, bgr, 1, cv::LINE_AA);
}

// Hershey fonts have no degree sign: the number, a small ring raised, the hemisphere letter.
void putDegrees(cv::Mat& image, const std::string& number, char hemisphere, cv::Point at) {
  putText(image, number, at);
  const int x = at.x + textSize(number).width + 3;
  cv::circle(image, {x, at.y - 8}, 2, kInk, 1, cv::LINE_AA);
  putText(image, std::string(1, hemisphere), {x + 4, at.y});
}
int degreesWidth(const std::string& number) {
  return textSize(number).width + 7 + textSize("N").width;
}

// The largest round length (1, 2 or 5 × 10^k) not above `v`.
double roundDown(double v) {
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (const double f : {5.0, 2.0}) {
    if (f * decade <= v) return f * decade;
  }
  return decade;
}

// Digits after the point that a multiple of `step` needs.
int decimalsOf(double step) {
  return std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
}

std::string fixed(double v, int decimals) {
  return cv::format("%.*f", decimals, v);
}

// Ticks of the map CRS: x along the bottom edge, y along the left one, about every 120 px.
void drawGridTicks(MapPicture& pic, const geometry::GridSpec& spec, const cv::Rect& area) {
  const double m_per_px = spec.cell_size / pic.scale;
  const double step = roundStep(std::max(area.width, area.height) * m_per_px,
                                std::max(area.width, area.height) / 120.0);
  const int decimals = decimalsOf(step);
  for (const double x : multiplesIn(spec.minX(), spec.maxX(), step)) {
    const int px = area.x + static_cast<int>(std::lround((x - spec.minX()) / m_per_px));
    cv::line(pic.image, {px, area.br().y}, {px, area.br().y + 5}, kInk, 1);
    const std::string label = fixed(x, decimals);
    putText(pic.image, label, {px - textSize(label).width / 2, area.br().y + 18});
    pic.ticks.push_back({MapPicture::Tick::Axis::X, x, px});
  }
  for (const double y : multiplesIn(spec.minY(), spec.maxY(), step)) {
    const int py = area.y + static_cast<int>(std::lround((spec.maxY() - y) / m_per_px));
    cv::line(pic.image, {area.x - 5, py}, {area.x, py}, kInk, 1);
    const std::string label = fixed(y, decimals);
    putText(pic.image, label, {area.x - 8 - textSize(label).width, py + 4});
    pic.ticks.push_back({MapPicture::Tick::Axis::Y, y, py});
  }
}

// Where along an edge a coordinate that varies monotonically along it takes each multiple of
// `step`: the edge is sampled every few pixels through PROJ and the crossings interpolated.
struct EdgeCrossing {
  double value = 0.0;
  double at = 0.0;  // [px] along the edge
};
std::vector<EdgeCrossing> crossings(const std::vector<double>& along,
                                    const std::vector<double>& values, double step) {
  std::vector<EdgeCrossing> out;
  for (std::size_t i = 0; i + 1 < values.size(); ++i) {
    const double a = values[i], b = values[i + 1];
    for (const double v : multiplesIn(std::min(a, b), std::max(a, b), step)) {
      if (a == b) continue;
      const double t = (v - a) / (b - a);
      if (t < 0.0 || t >= 1.0) continue;  // each crossing once, at its sample interval
      out.push_back({v, along[i] + t * (along[i + 1] - along[i])});
    }
  }
  if (!values.empty() && std::fmod(values.back(), step) == 0.0) {
    out.push_back({values.back(), along.back()});
  }
  return out;
}

// Longitude ticks along the top edge and latitude ticks along the right one (WGS 84).
// Returns false when the map has no CRS that PROJ can convert.
bool drawLonLatTicks(MapPicture& pic, const geometry::GridSpec& spec, const cv::Rect& area) {
  const double m_per_px = spec.cell_size / pic.scale;
  std::vector<Eigen::Vector2d> top, right;
  std::vector<double> along_top, along_right;
  for (int px = 0; px <= area.width; px += 4) {
    along_top.push_back(px);
    top.emplace_back(spec.minX() + px * m_per_px, spec.maxY());
  }
  for (int py = 0; py <= area.height; py += 4) {
    along_right.push_back(py);
    right.emplace_back(spec.maxX(), spec.maxY() - py * m_per_px);
  }
  std::vector<Eigen::Vector2d> edges = top;  // one PROJ transformation for both edges
  edges.insert(edges.end(), right.begin(), right.end());
  std::vector<Eigen::Vector2d> ll;
  try {
    ll = geometry::toLonLat(edges, spec.crs_wkt);
  } catch (const InputError&) {
    return false;
  }
  std::vector<double> lon, lat;
  for (std::size_t i = 0; i < top.size(); ++i) lon.push_back(ll[i].x());
  for (std::size_t i = top.size(); i < ll.size(); ++i) lat.push_back(ll[i].y());
  auto span = [](const std::vector<double>& v) {
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return std::max(*hi - *lo, 1e-9);
  };
  const double lon_step = roundStep(span(lon), std::max(2.0, area.width / 150.0));
  const double lat_step = roundStep(span(lat), std::max(2.0, area.height / 120.0));
  for (const EdgeCrossing& c : crossings(along_top, lon, lon_step)) {
    const int px = area.x + static_cast<int>(std::lround(c.at));
    cv::line(pic.image, {px, area.y - 5}, {px, area.y}, kInk, 1);
    const std::string number = fixed(std::abs(c.value), decimalsOf(lon_step));
    putDegrees(pic.image, number, c.value < 0 ? 'W' : 'E',
               {px - degreesWidth(number) / 2, area.y - 8});
    pic.ticks.push_back({MapPicture::Tick::Axis::Lon, c.value, px});
  }
  for (const EdgeCrossing& c : crossings(along_right, lat, lat_step)) {
    const int py = area.y + static_cast<int>(std::lround(c.at));
    cv::line(pic.image, {area.br().x, py}, {area.br().x + 5, py}, kInk, 1);
    const std::string number = fixed(std::abs(c.value), decimalsOf(lat_step));
    putDegrees(pic.image, number, c.value < 0 ? 'S' : 'N', {area.br().x + 8, py + 4});
    pic.ticks.push_back({MapPicture::Tick::Axis::Lat, c.value, py});
  }
  return true;
}

// A bar of alternating black and white quarters standing for a round length about a quarter
// of the map's width, labelled at its ends.
void drawScaleBar(MapPicture& pic, const geometry::GridSpec& spec, cv::Point at) {
  const double m_per_px = spec.cell_size / pic.scale;
  const double metres = roundDown(spec.width() / 4.0);
  const int length = static_cast<int>(std::lround(metres / m_per_px));
  const cv::Rect bar(at, cv::Size(std::max(1, length), 7));
  for (int q = 0; q < 4; ++q) {
    const int x0 = bar.x + q * bar.width / 4, x1 = bar.x + (q + 1) * bar.width / 4;
    cv::rectangle(pic.image, cv::Rect(x0, bar.y, std::max(1, x1 - x0), bar.height),
                  q % 2 == 0 ? cv::Scalar(0, 0, 0) : cv::Scalar(255, 255, 255), cv::FILLED);
  }
  cv::rectangle(pic.image, bar, {0, 0, 0}, 1);
  const bool km = metres >= 1000.0;
  const std::string end =
      km ? geometry::formatNumber(metres / 1000.0) + " km" : geometry::formatNumber(metres) + " m";
  putText(pic.image, "0", {bar.x - 3, bar.br().y + 15});
  putText(pic.image, end, {bar.br().x - textSize(end).width / 2, bar.br().y + 15});
  pic.scale_bar = {metres, bar};
}

// An arrow pointing to true north at the map centre (the meridian through it), or to grid north
// when the map has no CRS; "N" at its tip.
void drawNorthArrow(MapPicture& pic, const geometry::GridSpec& spec, cv::Point centre) {
  double angle = 0.0;  // clockwise from grid north [rad]
  bool true_north = false;
  try {
    const Eigen::Vector2d c(0.5 * (spec.minX() + spec.maxX()), 0.5 * (spec.minY() + spec.maxY()));
    const Eigen::Vector2d ll = geometry::toLonLat({c}, spec.crs_wkt).front();
    const Eigen::Vector2d north =
        geometry::fromLonLat({Eigen::Vector2d(ll.x(), ll.y() + 0.01)}, spec.crs_wkt).front();
    angle = std::atan2(north.x() - c.x(), north.y() - c.y());
    true_north = true;
  } catch (const InputError&) {
  }
  const double half = 16.0;
  const cv::Point2d d(std::sin(angle), -std::cos(angle));  // picture y points down
  const cv::Point tip(static_cast<int>(std::lround(centre.x + half * d.x)),
                      static_cast<int>(std::lround(centre.y + half * d.y)));
  const cv::Point tail(static_cast<int>(std::lround(centre.x - half * d.x)),
                       static_cast<int>(std::lround(centre.y - half * d.y)));
  const cv::Point2d n(-d.y, d.x);  // across the arrow
  const std::vector<cv::Point> head = {
      tip,
      cv::Point(static_cast<int>(std::lround(tip.x - 9 * d.x + 5 * n.x)),
                static_cast<int>(std::lround(tip.y - 9 * d.y + 5 * n.y))),
      cv::Point(static_cast<int>(std::lround(tip.x - 9 * d.x - 5 * n.x)),
                static_cast<int>(std::lround(tip.y - 9 * d.y - 5 * n.y)))};
  cv::line(pic.image, tail, tip, {0, 0, 0}, 2, cv::LINE_AA);
  cv::fillConvexPoly(pic.image, head, {0, 0, 0}, cv::LINE_AA);
  putText(pic.image, "N", {tip.x + 7, tip.y + 6}, 0.5, {0, 0, 0});
  pic.north = {tail, tip, angle * 180.0 / CV_PI, true_north};
}

}  // namespace

double roundStep(double range, double count) {
  const double raw = range / count;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double f : {1.0, 2.0, 5.0}) {
    if (f * decade >= raw) return f * decade;
  }
  return 10.0 * decade;
}

std::vector<double> multiplesIn(double lo, double hi, double step) {
  std::vector<double> out;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1.0) {
    out.push_back(k * step);
  }
  return out;
}

cv::Point MapPicture::toPixel(const geometry::GridSpec& spec, const Eigen::Vector2d& world) const {
  const Eigen::Vector2d g = geometry::worldToGrid(spec, world);
  return {static_cast<int>(std::lround(offset.x + g.x() * scale)),
          static_cast<int>(std::lround(offset.y + g.y() * scale))};
}

MapPicture renderProbability(const geometry::Raster<float>& p,
                             const geometry::Raster<float>& obstacle, const std::string& title,
                             const std::string& colour_label, double threshold) {
  const geometry::GridSpec& spec = p.spec();
  const int long_side = std::max(p.rows(), p.cols());
  MapPicture pic;
  pic.scale = std::max(0.125, std::floor(kTargetLongSide / static_cast<double>(long_side) * 8) / 8);
  if (pic.scale >= 1.0) pic.scale = std::floor(pic.scale);
  const int w = std::max(1, static_cast<int>(std::lround(p.cols() * pic.scale)));
  const int h = std::max(1, static_cast<int>(std::lround(p.rows() * pic.scale)));
  pic.offset = {static_cast<double>(kLeft), static_cast<double>(kTop)};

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

  const int bar_h = std::max(60, std::min(h, 400));
  const int height = kTop + std::max(h + kBelow + kFooter, bar_h + 30);
  pic.image =
      cv::Mat(height, kLeft + w + kRightBand + kBarWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Rect area(kLeft, kTop, w, h);
  map_img.copyTo(pic.image(area));
  cv::rectangle(pic.image, area.tl() - cv::Point(1, 1), area.br(), kInk, 1);
  putText(pic.image, title, {kLeft, 22}, 0.55, {0, 0, 0});
  drawGridTicks(pic, spec, area);
  const bool lon_lat = drawLonLatTicks(pic, spec, area);

  // Colour bar with ticks; the high-probability threshold marked.
  const int bx = kLeft + w + kRightBand + 6;
  for (int y = 0; y < bar_h; ++y) {
    const cv::Vec3b c = rampColor(1.0 - static_cast<double>(y) / (bar_h - 1));
    cv::line(pic.image, {bx, kTop + y}, {bx + 16, kTop + y}, cv::Scalar(c[0], c[1], c[2]));
  }
  cv::rectangle(pic.image, {bx, kTop}, {bx + 16, kTop + bar_h - 1}, {0, 0, 0});
  for (int k = 0; k <= 5; ++k) {
    const double v = k / 5.0;
    const int y = kTop + static_cast<int>(std::lround((1.0 - v) * (bar_h - 1)));
    cv::line(pic.image, {bx + 16, y}, {bx + 20, y}, {0, 0, 0});
    putText(pic.image, cv::format("%.1f", v), {bx + 23, y + 4}, 0.4);
  }
  const int y_tau =
      kTop + static_cast<int>(std::lround((1.0 - std::clamp(threshold, 0.0, 1.0)) * (bar_h - 1)));
  cv::line(pic.image, {bx - 3, y_tau}, {bx + 19, y_tau}, {255, 0, 0}, 2);
  putText(pic.image, colour_label, {bx, kTop + bar_h + 16}, 0.45, {0, 0, 0});

  // The footer: scale bar, the CRS, and the north arrow under the latitude labels.
  const int footer = kTop + h + kBelow;
  drawScaleBar(pic, spec, {kLeft, footer + 8});
  const std::string crs =
      "x, y [m]: " + crsName(spec.crs_wkt) + (lon_lat ? "; latitude, longitude: WGS 84" : "");
  const int crs_x = std::max(pic.scale_bar.bar.br().x + 40, kLeft + w / 3);
  putText(pic.image, crs, {crs_x, footer + 16}, 0.4);
  drawNorthArrow(pic, spec, {kLeft + w + kRightBand / 2, footer + 26});
  const std::string north = pic.north.true_north
                                ? cv::format("north arrow: true north, %.2f deg from grid north",
                                             pic.north.grid_angle_deg)
                                : std::string("north arrow: grid north (the map has no CRS)");
  putText(pic.image, north, {crs_x, footer + 36}, 0.4);
  pic.footer_bottom = footer + kFooter;
  return pic;
}

void drawLegend(MapPicture& pic, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  constexpr int kRow = 22, kSample = 30, kGap = 18;  // [px]
  const int left = 10, right = pic.image.cols - 10;
  // Lay the entries out first: the picture grows by the rows they need.
  std::vector<cv::Point> at;
  cv::Point cursor(left, 0);
  for (const LegendEntry& e : entries) {
    const int width = kSample + 6 + textSize(e.label).width;
    if (cursor.x > left && cursor.x + width > right) cursor = {left, cursor.y + kRow};
    at.push_back(cursor);
    cursor.x += width + kGap;
  }
  const int top = pic.footer_bottom + 4;
  const int needed = top + cursor.y + kRow + 8;
  if (needed > pic.image.rows) {
    cv::copyMakeBorder(pic.image, pic.image, 0, needed - pic.image.rows, 0, 0, cv::BORDER_CONSTANT,
                       cv::Scalar(255, 255, 255));
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const cv::Rect sample(at[i].x, top + at[i].y + 3, kSample, kRow - 8);
    if (entries[i].draw) entries[i].draw(pic.image, sample);
    putText(pic.image, entries[i].label, {sample.br().x + 6, sample.y + sample.height - 2});
    pic.legend.emplace_back(entries[i].label, sample);
  }
  pic.footer_bottom = needed;
}

LegendEntry lineEntry(const std::string& label, const cv::Scalar& bgr, int thickness) {
  return {label, [bgr, thickness](cv::Mat& image, const cv::Rect& r) {
            const int y = r.y + r.height / 2;
            cv::line(image, {r.x, y}, {r.br().x, y}, bgr, thickness, cv::LINE_AA);
          }};
}

LegendEntry boxEntry(const std::string& label, const cv::Scalar& bgr) {
  return {label, [bgr](cv::Mat& image, const cv::Rect& r) {
            cv::rectangle(image, r, bgr, cv::FILLED);
            cv::rectangle(image, r, kInk, 1);
          }};
}

namespace {

// The part of the picture the grid covers: marks are drawn clipped to it.
cv::Rect mapArea(const MapPicture& pic, const geometry::GridSpec& spec) {
  return {static_cast<int>(pic.offset.x), static_cast<int>(pic.offset.y),
          static_cast<int>(std::lround(spec.cols * pic.scale)),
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

// OpenCV draws no dashes: the polyline is cut into pieces, the pattern running on over corners.
void drawStyledLine(cv::Mat& image, const std::vector<cv::Point>& pts, const cv::Scalar& color,
                    int thick, LineStyle style) {
  if (style == LineStyle::Solid) {
    cv::polylines(image, pts, false, color, thick, cv::LINE_AA);
    return;
  }
  const double on = style == LineStyle::Dashed ? 9.0 : 1.0;  // [px]
  const double period = on + (style == LineStyle::Dashed ? 6.0 : 4.0);
  double phase = 0.0;  // how far into the current period [px]
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const cv::Point2d a = pts[i];
    const cv::Point2d d = cv::Point2d(pts[i + 1]) - a;
    const double length = std::hypot(d.x, d.y);
    for (double t = 0.0; t < length;) {
      const bool drawn = phase < on;
      const double step = std::min(length - t, (drawn ? on : period) - phase);
      if (drawn) {
        const cv::Point2d from = a + d * (t / length), to = a + d * ((t + step) / length);
        cv::line(image,
                 {static_cast<int>(std::lround(from.x)), static_cast<int>(std::lround(from.y))},
                 {static_cast<int>(std::lround(to.x)), static_cast<int>(std::lround(to.y))}, color,
                 thick, cv::LINE_AA);
      }
      t += step;
      phase += step;
      if (phase >= period) phase = 0.0;
    }
  }
}

const cv::Scalar kSearchAreaColour(200, 90,
                                   0);  // blue: apart from the red ramp and the black no-fly

void drawSearchArea(MapPicture& pic, const geometry::GridSpec& spec,
                    const std::vector<geometry::Polygon>& polygons) {
  for (const auto& p : polygons) {
    for (std::size_t k = 0; k <= p.holes.size(); ++k) {
      const geometry::Ring& ring = k == 0 ? p.outer : p.holes[k - 1];
      std::vector<cv::Point> pixels;
      for (const auto& v : ring) pixels.push_back(pic.toPixel(spec, v));
      if (!pixels.empty()) pixels.push_back(pixels.front());
      drawStyledLine(pic.image, pixels, kSearchAreaColour, 2, LineStyle::Dashed);
    }
  }
}

LegendEntry searchAreaEntry(bool polygons) {
  if (!polygons) {
    return {"search area: the map extent",
            [](cv::Mat& image, const cv::Rect& r) { cv::rectangle(image, r, kInk, 1); }};
  }
  return {
      "search area (nothing outside is entered or counted)", [](cv::Mat& image, const cv::Rect& r) {
        const int y = r.y + r.height / 2;
        drawStyledLine(image, {{r.x, y}, {r.br().x, y}}, kSearchAreaColour, 2, LineStyle::Dashed);
      }};
}

std::vector<unsigned char> encodePng(const cv::Mat& image) {
  std::vector<unsigned char> png;
  // zlib's default level: a third of the size of OpenCV's default (pictures go inline into
  // reports) at a fraction of the time of level 9.
  if (!cv::imencode(".png", image, png, {cv::IMWRITE_PNG_COMPRESSION, 6})) {
    throw Error("cannot encode a PNG image");
  }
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
  drawSearchArea(pic, spec, marks.search_area);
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
  std::vector<LegendEntry> legend{boxEntry("obstacle cells (not entered)", {128, 128, 128})};
  if (!obstacles.empty()) legend.push_back(lineEntry("no-fly zones", {0, 0, 0}, 2));
  if (!marks.roads.empty()) legend.push_back(lineEntry("roads", {110, 60, 30}, 1));
  if (!marks.history_tracks.empty()) {
    legend.push_back(lineEntry("past tracks (history)", history_colour, 1));
  }
  if (!marks.history_points.empty()) {
    legend.push_back(
        {"past sightings (history)", [history_colour](cv::Mat& image, const cv::Rect& r) {
           cv::circle(image, (r.tl() + r.br()) / 2, 3, history_colour, cv::FILLED, cv::LINE_AA);
         }});
  }
  if (marks.last_known) {
    legend.push_back({"last known position (LKP)", [](cv::Mat& image, const cv::Rect& r) {
                        cv::drawMarker(image, (r.tl() + r.br()) / 2, {255, 90, 0}, cv::MARKER_CROSS,
                                       12, 2, cv::LINE_AA);
                      }});
    if (!marks.rings.empty()) {
      legend.push_back(
          lineEntry("LKP distance rings: share of subjects found within", {40, 40, 40}, 1));
    }
  }
  legend.push_back(searchAreaEntry(!marks.search_area.empty()));
  drawLegend(pic, legend);
  return encodePng(pic.image);
}

}  // namespace deroa::mapbuild
