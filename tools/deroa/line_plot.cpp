// SPDX-License-Identifier: MIT
#include "line_plot.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "deroa/mapbuild/preview.hpp"

namespace deroa::cli {

namespace {

constexpr int kWidth = 820, kHeight = 480;
constexpr int kLeft = 80, kRight = 230, kTop = 52, kBottom = 60;  // [px]

void text(cv::Mat& img, const std::string& s, cv::Point at, double font = 0.42) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, font, {0, 0, 0}, 1, cv::LINE_AA);
}

std::string shortNumber(double v) {
  if (std::abs(v) < 1e-12) v = 0.0;  // no "-0" at the origin
  std::ostringstream s;
  s << std::setprecision(3) << v;
  return s.str();
}

// Round values spanning [lo, hi] in about five steps.
std::vector<double> roundTicks(double lo, double hi) {
  return mapbuild::multiplesIn(lo, hi, mapbuild::roundStep(hi - lo, 5.0));
}

// Bounds are dashed.
void line(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& bgr, bool dashed) {
  mapbuild::drawStyledLine(img, {a, b}, bgr, 2,
                           dashed ? mapbuild::LineStyle::Dashed : mapbuild::LineStyle::Solid);
}

}  // namespace

std::vector<unsigned char> linePlotPng(const PlotAxes& axes,
                                       const std::vector<PlotSeries>& series) {
  cv::Mat img(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  double x_lo = 1e300, x_hi = -1e300, lo = 1e300, hi = -1e300;
  for (const PlotSeries& s : series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double d = s.spread.empty() ? 0.0 : s.spread[i];
      x_lo = std::min(x_lo, s.x[i]);
      x_hi = std::max(x_hi, s.x[i]);
      lo = std::min(lo, s.y[i] - d);
      hi = std::max(hi, s.y[i] + d);
    }
  }
  if (x_lo > x_hi) x_lo = x_hi = 0.0;  // no data: empty axes
  if (lo > hi) lo = hi = 0.0;
  if (axes.y_from_zero) lo = std::min(lo, 0.0);
  if (!(hi > lo)) hi = lo + 1.0;
  auto scaled = [&](double x) { return axes.log_x ? std::log10(x) : x; };
  const double x0 = scaled(x_lo);
  const double x1 = x_hi > x_lo ? scaled(x_hi) : x0 + 1.0;
  auto px = [&](double x) {
    return kLeft +
           static_cast<int>(std::lround((scaled(x) - x0) / (x1 - x0) * (kWidth - kLeft - kRight)));
  };
  auto py = [&](double y) {
    return kHeight - kBottom -
           static_cast<int>(std::lround((y - lo) / (hi - lo) * (kHeight - kTop - kBottom)));
  };
  cv::rectangle(img, {kLeft, kTop}, {kWidth - kRight, kHeight - kBottom}, {0, 0, 0}, 1);
  for (const double y : roundTicks(lo, hi)) {
    cv::line(img, {kLeft, py(y)}, {kWidth - kRight, py(y)}, {230, 230, 230}, 1);
    text(img, shortNumber(y), {8, py(y) + 4}, 0.4);
  }
  const std::vector<double> x_ticks =
      axes.x_ticks.empty() ? roundTicks(x_lo, x_hi > x_lo ? x_hi : x_lo + 1.0) : axes.x_ticks;
  for (const double x : x_ticks) {
    if (x < x_lo - 1e-9 || x > std::max(x_hi, x_lo + 1.0) + 1e-9) continue;
    cv::line(img, {px(x), kHeight - kBottom}, {px(x), kHeight - kBottom + 5}, {0, 0, 0}, 1);
    text(img, shortNumber(x), {px(x) - 10, kHeight - kBottom + 18}, 0.4);
  }
  text(img, axes.x_label, {kLeft + (kWidth - kLeft - kRight) / 2 - 80, kHeight - 15}, 0.5);
  text(img, axes.y_label, {kLeft, kTop - 6}, 0.42);
  text(img, axes.title, {kLeft, 22}, 0.5);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const cv::Point p{px(s.x[i]), py(s.y[i])};
      if (!s.spread.empty()) {
        const int y0 = py(s.y[i] - s.spread[i]), y1 = py(s.y[i] + s.spread[i]);
        cv::line(img, {p.x, y0}, {p.x, y1}, s.bgr, 1);
        cv::line(img, {p.x - 4, y0}, {p.x + 4, y0}, s.bgr, 1);
        cv::line(img, {p.x - 4, y1}, {p.x + 4, y1}, s.bgr, 1);
      }
      if (s.markers) cv::circle(img, p, 3, s.bgr, cv::FILLED);
      if (i == 0) continue;
      line(img, {px(s.x[i - 1]), py(s.y[i - 1])}, p, s.bgr, s.dashed);
    }
    const int y = kTop + 20 + 22 * static_cast<int>(k);
    const cv::Point a{kWidth - kRight + 15, y}, b{kWidth - kRight + 45, y};
    line(img, a, b, s.bgr, s.dashed);
    text(img, s.label, {kWidth - kRight + 52, y + 5}, 0.45);
  }
  return mapbuild::encodePng(img);
}

}  // namespace deroa::cli
