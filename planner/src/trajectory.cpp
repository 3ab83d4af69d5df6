// SPDX-License-Identifier: MIT
#include "deroa/planner/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace deroa::planner {

namespace {

Eigen::Vector2d lerp(const TimedPoint& p, const TimedPoint& q, double t) {
  const double dt = q.t - p.t;
  const double w = dt > 0.0 ? std::clamp((t - p.t) / dt, 0.0, 1.0) : 0.0;
  return {p.x + w * (q.x - p.x), p.y + w * (q.y - p.y)};
}

/// Minimum of |r0 + τ(r1 − r0)| over τ ∈ [0, 1].
double linearMinNorm(const Eigen::Vector2d& r0, const Eigen::Vector2d& r1) {
  const Eigen::Vector2d d = r1 - r0;
  const double dd = d.squaredNorm();
  double tau = 0.0;
  if (dd > 0.0) {
    tau = std::clamp(-r0.dot(d) / dd, 0.0, 1.0);
  }
  return (r0 + tau * d).norm();
}

/// Position on b at t, given `k` = last index with b[k].t ≤ t (or 0 when t precedes b).
Eigen::Vector2d positionFrom(const TimedPath& b, int k, double t) {
  const int n = static_cast<int>(b.size());
  if (t <= b[0].t) {
    return {b[0].x, b[0].y};
  }
  if (k >= n - 1) {
    return {b[n - 1].x, b[n - 1].y};
  }
  return lerp(b[k], b[k + 1], t);
}

/// Moves `cursor` to the last index of b with t ≤ t0 (0 when t0 precedes b; any start value
/// works, a valid one saves the walk) and returns the first index with t > t0.
int seekAfter(const TimedPath& b, double t0, int& cursor) {
  const int n = static_cast<int>(b.size());
  if (cursor < 0 || cursor >= n || b[cursor].t > t0) {
    cursor = 0;
  }
  while (cursor + 1 < n && b[cursor + 1].t <= t0) {
    ++cursor;
  }
  return b[cursor].t <= t0 ? cursor + 1 : cursor;
}

}  // namespace

Eigen::Vector2d positionAt(const TimedPath& path, double t) {
  if (path.empty()) {
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  }
  auto it = std::upper_bound(path.begin(), path.end(), t,
                             [](double v, const TimedPoint& p) { return v < p.t; });
  const int k = std::max(0, static_cast<int>(it - path.begin()) - 1);
  return positionFrom(path, k, t);
}

double segmentMinDistance(const TimedPoint& a0, const TimedPoint& a1, const TimedPath& b,
                          int& cursor, double* end_distance) {
  const int n = static_cast<int>(b.size());
  if (n == 0) {
    if (end_distance != nullptr) {
      *end_distance = std::numeric_limits<double>::infinity();
    }
    return std::numeric_limits<double>::infinity();
  }
  int j = seekAfter(b, a0.t, cursor);  // first b index with t > a0.t
  Eigen::Vector2d pa(a0.x, a0.y);
  Eigen::Vector2d pb = positionFrom(b, cursor, a0.t);
  double best = std::numeric_limits<double>::infinity();
  while (true) {
    double tn = a1.t;
    int kn = std::max(0, j - 1);
    if (j < n && b[j].t < a1.t) {
      tn = b[j].t;
      kn = j;
      ++j;
    }
    const Eigen::Vector2d pan = lerp(a0, a1, tn);
    const Eigen::Vector2d pbn = positionFrom(b, kn, tn);
    best = std::min(best, linearMinNorm(pa - pb, pan - pbn));
    if (tn >= a1.t) {
      if (end_distance != nullptr) {
        *end_distance = (pan - pbn).norm();
      }
      break;
    }
    pa = pan;
    pb = pbn;
  }
  return best;
}

double segmentEndDistanceSquared(const TimedPoint& a0, const TimedPoint& a1, const TimedPath& b,
                                 int& cursor) {
  const int n = static_cast<int>(b.size());
  if (n == 0) {
    return std::numeric_limits<double>::infinity();
  }
  // The last step of segmentMinDistance's walk, reached without its distance computations.
  int j = seekAfter(b, a0.t, cursor);
  while (j < n && b[j].t < a1.t) {
    ++j;
  }
  // lerp(a0, a1, a1.t) without its division: the weight is dt / dt, exactly 1.
  const Eigen::Vector2d pan = a1.t - a0.t > 0.0
                                  ? Eigen::Vector2d(a0.x + (a1.x - a0.x), a0.y + (a1.y - a0.y))
                                  : Eigen::Vector2d(a0.x, a0.y);
  const Eigen::Vector2d pbn = positionFrom(b, std::max(0, j - 1), a1.t);
  return (pan - pbn).squaredNorm();
}

double pathMinDistance(const TimedPath& a, const TimedPath& b) {
  if (a.empty() || b.empty()) {
    return std::numeric_limits<double>::infinity();
  }
  const double t0 = std::max(a.front().t, b.front().t);
  const double t1 = std::min(a.back().t, b.back().t);
  if (t0 > t1) {
    return std::numeric_limits<double>::infinity();
  }
  // Union of breakpoints within [t0, t1]; both motions are linear between them.
  std::vector<double> ts{t0, t1};
  for (const auto& p : a) {
    if (p.t > t0 && p.t < t1) {
      ts.push_back(p.t);
    }
  }
  for (const auto& p : b) {
    if (p.t > t0 && p.t < t1) {
      ts.push_back(p.t);
    }
  }
  std::sort(ts.begin(), ts.end());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    const Eigen::Vector2d r0 = positionAt(a, ts[i]) - positionAt(b, ts[i]);
    const Eigen::Vector2d r1 = positionAt(a, ts[i + 1]) - positionAt(b, ts[i + 1]);
    best = std::min(best, linearMinNorm(r0, r1));
  }
  if (ts.size() == 2 && t0 == t1) {
    best = (positionAt(a, t0) - positionAt(b, t0)).norm();
  }
  return best;
}

}  // namespace deroa::planner
