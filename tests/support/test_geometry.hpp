// SPDX-License-Identifier: MIT
// Naive reference geometry for the tests: Liang–Barsky clipping of a segment against a closed
// box, even-odd point-in-polygon, and point–segment distance.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace deroa::test {

/// Parameter interval [t0, t1] ⊂ [0,1] of the segment p→q inside the closed box
/// [xmin, xmax] × [ymin, ymax], or nullopt when they do not meet.
inline std::optional<std::pair<double, double>> clipSegment(const Eigen::Vector2d& p,
                                                            const Eigen::Vector2d& q, double xmin,
                                                            double xmax, double ymin, double ymax) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = q.x() - p.x(), dy = q.y() - p.y();
  const double pk[4] = {-dx, dx, -dy, dy};
  const double qk[4] = {p.x() - xmin, xmax - p.x(), p.y() - ymin, ymax - p.y()};
  for (int k = 0; k < 4; ++k) {
    if (pk[k] == 0.0) {
      if (qk[k] < 0.0) return std::nullopt;  // parallel and outside
      continue;
    }
    const double r = qk[k] / pk[k];
    if (pk[k] < 0.0) {
      t0 = std::max(t0, r);
    } else {
      t1 = std::min(t1, r);
    }
    if (t0 > t1) return std::nullopt;
  }
  return std::make_pair(t0, t1);
}

/// Even-odd test over all rings (outer and holes): true strictly inside the region.
inline bool insideEvenOdd(const std::vector<std::vector<Eigen::Vector2d>>& rings,
                          const Eigen::Vector2d& pt) {
  bool inside = false;
  for (const auto& ring : rings) {
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const auto& a = ring[i];
      const auto& b = ring[j];
      if ((a.y() > pt.y()) != (b.y() > pt.y())) {
        const double x = a.x() + (pt.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
        if (pt.x() < x) inside = !inside;
      }
    }
  }
  return inside;
}

inline double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                   const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// Signed area of a ring (positive when counter-clockwise).
inline double signedArea(const std::vector<Eigen::Vector2d>& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const auto& p = ring[i];
    const auto& q = ring[(i + 1) % ring.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return twice / 2.0;
}

}  // namespace deroa::test
