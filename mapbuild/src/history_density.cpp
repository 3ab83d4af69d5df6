// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/history_density.hpp"

#include <algorithm>
#include <cmath>

namespace deroa::mapbuild {

namespace {

void addToCell(cv::Mat& cells, const geometry::GridSpec& spec, double col, double row, double w) {
  const int c = static_cast<int>(std::floor(col));
  const int r = static_cast<int>(std::floor(row));
  if (r >= 0 && r < spec.rows && c >= 0 && c < spec.cols) cells.at<double>(r, c) += w;
}

}  // namespace

cv::Mat depositedWeights(const geometry::GridSpec& spec,
                         const std::vector<HistoryDeposit>& deposits) {
  cv::Mat cells = cv::Mat::zeros(spec.rows, spec.cols, CV_64F);
  // Grid coordinates: column = (x − x0) / cell, row = (y0 − y) / cell (rows run south).
  const auto grid = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d((p.x() - spec.origin.x()) / spec.cell_size,
                           (spec.origin.y() - p.y()) / spec.cell_size);
  };
  std::vector<double> cuts;
  for (const HistoryDeposit& d : deposits) {
    const Eigen::Vector2d a = grid(d.a), b = grid(d.b);
    if (d.a == d.b) {
      addToCell(cells, spec, a.x(), a.y(), d.weight);
      continue;
    }
    // The segment cut where it crosses cell edges; each piece lies in one cell, found from
    // its midpoint, and leaves its length (in cells) times the weight there.
    cuts.assign({0.0, 1.0});
    for (int axis = 0; axis < 2; ++axis) {
      const double lo = std::min(a[axis], b[axis]), hi = std::max(a[axis], b[axis]);
      for (double k = std::floor(lo) + 1.0; k < hi; k += 1.0) {
        cuts.push_back((k - a[axis]) / (b[axis] - a[axis]));
      }
    }
    std::sort(cuts.begin(), cuts.end());
    const double length = (b - a).norm();
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const double t0 = cuts[i], t1 = cuts[i + 1];
      if (t1 <= t0) continue;
      const Eigen::Vector2d mid = a + 0.5 * (t0 + t1) * (b - a);
      addToCell(cells, spec, mid.x(), mid.y(), d.weight * length * (t1 - t0));
    }
  }
  return cells;
}

double decayFactor(double age_s, double half_life_s) {
  return std::exp2(-age_s / half_life_s);
}

}  // namespace deroa::mapbuild
