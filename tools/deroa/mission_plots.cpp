// SPDX-License-Identifier: MIT
#include "mission_plots.hpp"

#include "deroa/geometry/format.hpp"

#include "line_plot.hpp"

namespace deroa::cli {

namespace {

const cv::Scalar kMetric(180, 100, 30), kBound(60, 60, 60);  // BGR: blue; grey

// A metric over mission time and its bound, as percentages.
std::vector<unsigned char> overTime(const std::string& title, const std::string& metric,
                                    const std::string& bound, const std::vector<double>& minutes,
                                    const std::vector<double>& values,
                                    const std::vector<double>& bounds) {
  auto percent = [](std::vector<double> v) {
    for (double& x : v) x *= 100.0;
    return v;
  };
  PlotAxes axes;
  axes.title = title;
  axes.x_label = "mission time [min]";
  axes.y_label = "[%]";
  std::vector<double> x{0.0}, y{0.0}, b{0.0};  // nothing seen before take-off
  x.insert(x.end(), minutes.begin(), minutes.end());
  const std::vector<double> vy = percent(values), vb = percent(bounds);
  y.insert(y.end(), vy.begin(), vy.end());
  b.insert(b.end(), vb.begin(), vb.end());
  return linePlotPng(
      axes, {{metric, x, y, {}, kMetric, false, false}, {bound, x, b, {}, kBound, true, false}});
}

}  // namespace

std::vector<std::pair<std::string, std::vector<unsigned char>>> missionPlots(
    const planner::MissionResult& result) {
  const planner::Metrics& m = result.metrics;
  std::vector<double> minutes, cov, cov_bound, high, high_bound;
  for (const planner::CoverageSample& s : m.coverage_over_time) {
    minutes.push_back(s.minute);
    cov.push_back(s.coverage);
    cov_bound.push_back(s.coverage_bound);
    high.push_back(s.high_prob_coverage);
    high_bound.push_back(s.high_prob_bound);
  }
  std::vector<double> pos_minutes, pos, pos_bound;
  for (const planner::PosSample& s : m.pos_over_time) {
    pos_minutes.push_back(s.minute);
    pos.push_back(s.pos);
    pos_bound.push_back(s.bound);
  }
  const std::string tau = geometry::formatNumber(result.config.high_probability_threshold);
  return {
      {"plot-coverage.png", overTime("grid coverage rate over time (Eq. 8, fleet)", "coverage",
                                     "swath bound", minutes, cov, cov_bound)},
      {"plot-high-prob-coverage.png",
       overTime("high-probability coverage over time (prior p > " + tau + ")",
                "high-prob. coverage", "swath bound", minutes, high, high_bound)},
      {"plot-detection.png",
       overTime(m.targets_move ? "cumulative detection probability P(t) of the moving target"
                               : "probability of success so far (POS, Eq. 9)",
                m.targets_move ? "P(t)" : "POS", "best-cells bound", pos_minutes, pos, pos_bound)}};
}

}  // namespace deroa::cli
