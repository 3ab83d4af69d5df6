// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include <Eigen/Core>

namespace deroa::planner {

/// A UAV position at a time: world x, y of a cell centre [m] at mission time t [s].
struct TimedPoint {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
};

/// A piecewise-linear motion: the UAV flies straight at constant speed between consecutive
/// points (cell centres), times strictly increasing. Before the first point it is at the first
/// point, after the last one at the last (a conservative "holds position" assumption used for
/// neighbours whose shared plan ends early).
using TimedPath = std::vector<TimedPoint>;

/// Position on `path` at time t [m].
Eigen::Vector2d positionAt(const TimedPath& path, double t);

/// Smallest distance [m] between a UAV flying a0 → a1 during [ta0, ta1] and a UAV following
/// `b`, over that interval, exact for the piecewise-linear motions (every breakpoint of `b`
/// inside the interval splits it). `cursor` speeds up monotone queries: pass the same int for
/// increasing ta0 (start it at 0).
/// `end_distance`, when given, receives the distance at a1.t.
double segmentMinDistance(const TimedPoint& a0, const TimedPoint& a1, const TimedPath& b,
                          int& cursor, double* end_distance = nullptr);

/// The squared distance at a1.t of the same two motions: its std::sqrt is segmentMinDistance's
/// `end_distance` bit for bit, and it is much cheaper (no search over the interval, no square
/// root). Same `cursor` convention.
double segmentEndDistanceSquared(const TimedPoint& a0, const TimedPoint& a1, const TimedPath& b,
                                 int& cursor);

/// Smallest distance between two paths over the times both exist [m] (+inf when their time
/// spans do not overlap). Naive reference used by tests and checks.
double pathMinDistance(const TimedPath& a, const TimedPath& b);

}  // namespace deroa::planner
