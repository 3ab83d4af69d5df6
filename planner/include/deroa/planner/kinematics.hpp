// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cmath>

#include "deroa/geometry/grid_spec.hpp"

namespace deroa::planner {

/// Number of discrete headings (paper 2.2.2: eight grid directions).
inline constexpr int kHeadingCount = 8;

/// Heading h ∈ {0..7}: 0 = north, then clockwise in 45° steps (1 = NE, 2 = E, …, 7 = NW).
/// Row 0 is north, so "north" is row − 1.
///
///   7 (NW)   0 (N)   1 (NE)
///   6 (W)      x     2 (E)
///   5 (SW)   4 (S)   3 (SE)
inline constexpr std::array<int, kHeadingCount> kHeadingDRow{-1, -1, 0, 1, 1, 1, 0, -1};
inline constexpr std::array<int, kHeadingCount> kHeadingDCol{0, 1, 1, 1, 0, -1, -1, -1};

/// A turn strategy of one step (paper 3.1): −1 = 45° left (counter-clockwise), 0 = straight,
/// +1 = 45° right (clockwise).
using Turn = int;

/// Heading after applying a turn, wrapped to {0..7}.
inline constexpr int turnedHeading(int heading, Turn turn) {
  return (heading + turn + kHeadingCount) % kHeadingCount;
}

/// True for the four diagonal headings (odd indices), whose step is √2 cells long.
inline constexpr bool isDiagonal(int heading) {
  return (heading & 1) != 0;
}

/// Length of one step along `heading` [m]: cell_size, or √2·cell_size on a diagonal.
inline double stepLength(int heading, double cell_size_m) {
  return isDiagonal(heading) ? std::sqrt(2.0) * cell_size_m : cell_size_m;
}

/// Unit direction of a heading in world coordinates (x east, y north).
inline void headingUnit(int heading, double& ux, double& uy) {
  const double inv = isDiagonal(heading) ? 1.0 / std::sqrt(2.0) : 1.0;
  ux = kHeadingDCol[heading] * inv;
  uy = -kHeadingDRow[heading] * inv;
}

/// A UAV's discrete state: the cell it is over, its heading and the time it got there.
struct Pose {
  geometry::Cell cell;
  int heading = 0;
  double time_s = 0.0;  ///< mission time [s]
};

/// The pose after one step with `turn`: heading first turns by ±45° or not, then the UAV moves
/// to the neighbouring cell along the new heading, taking stepLength/speed seconds.
inline Pose stepPose(const Pose& pose, Turn turn, double cell_size_m, double speed_mps) {
  Pose next;
  next.heading = turnedHeading(pose.heading, turn);
  next.cell = {pose.cell.row + kHeadingDRow[next.heading],
               pose.cell.col + kHeadingDCol[next.heading]};
  next.time_s = pose.time_s + stepLength(next.heading, cell_size_m) / speed_mps;
  return next;
}

}  // namespace deroa::planner
