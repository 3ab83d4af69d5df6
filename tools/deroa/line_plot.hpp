// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace deroa::cli {

/// One line of a plot: points in x order, an optional ±`spread` error bar at each.
struct PlotSeries {
  std::string label;  ///< in the legend
  std::vector<double> x, y;
  std::vector<double> spread;  ///< empty, or one half-height per point
  cv::Scalar bgr;
  bool dashed = false;  ///< bounds are dashed
  bool markers = false;
};

struct PlotAxes {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_x = false;
  /// Where the x axis is labelled; empty: round values (1, 2 or 5 × 10^k) over the data.
  std::vector<double> x_ticks;
  bool y_from_zero = true;  ///< the y axis starts at 0 (or lower, when the data does)
};

/// A line plot (PNG bytes): the series over one pair of axes with a grid, the title, axis
/// labels and a legend at the right.
std::vector<unsigned char> linePlotPng(const PlotAxes& axes, const std::vector<PlotSeries>& series);

}  // namespace deroa::cli
