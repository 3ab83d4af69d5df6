// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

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

/// A turn strategy of one step (paper 3.1) in 45° steps: −1 = 45° left (counter-clockwise),
/// 0 = straight, +1 = 45° right (clockwise), ±2 = 90°, …, +4 = reversal.
using Turn = int;

/// The turns a vehicle may take per step (fleet.max_turn_deg), for a largest turn of m·45°:
/// {−m..+m} for m = 1 (the paper), 2, 3; for m = 4 (180°) the eight headings {−3..+4}, so +4 is
/// the reversal (−4 would be the same heading). Every planner draws, clamps, enumerates and
/// encodes turns through this set.
class TurnSet {
 public:
  TurnSet() = default;  ///< ±45°
  /// `max_turn` = m ∈ 1..4; throws std::invalid_argument otherwise.
  explicit TurnSet(int max_turn) : max_turn_(max_turn), lowest_(max_turn == 4 ? -3 : -max_turn) {
    if (max_turn < 1 || max_turn > 4) {
      throw std::invalid_argument("a largest turn of " + std::to_string(max_turn) +
                                  " x 45 degrees is not one of 1..4");
    }
  }

  int maxTurn() const { return max_turn_; }
  int maxTurnDeg() const { return 45 * max_turn_; }
  Turn lowest() const { return lowest_; }
  Turn highest() const { return max_turn_; }
  int size() const { return max_turn_ - lowest_ + 1; }
  Turn clamp(Turn turn) const { return std::clamp(turn, lowest_, max_turn_); }
  /// The digit of `turn` in base-size() plan codes (0 .. size() − 1).
  std::size_t digit(Turn turn) const { return static_cast<std::size_t>(turn - lowest_); }
  /// The turn of digit `d`: a uniform draw is fromDigit(uniformIndex(rng, size())).
  Turn fromDigit(int d) const { return lowest_ + d; }
  /// The turns in the order planners break ties in: straight, then the smaller turns first,
  /// left before right (0, −1, +1, −2, +2, …).
  const Turn* begin() const { return kByPreference.data(); }
  const Turn* end() const { return kByPreference.data() + size(); }

 private:
  // The first size() entries are exactly the set, for every m.
  static constexpr std::array<Turn, 8> kByPreference{0, -1, 1, -2, 2, -3, 3, 4};
  int max_turn_ = 1;
  Turn lowest_ = -1;
};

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

/// What a step's duration follows (fleet.step_time).
enum class StepTime {
  Distance,  ///< its length / speed: a diagonal step takes √2 longer (the paper)
  Uniform,   ///< cell_size / speed for every step, the grid-world convention of moving-target
             ///< benchmarks (one cell per step in any direction): diagonals are flown √2 faster
};

/// Everything a step's duration depends on.
struct StepTiming {
  double cell_size_m = 1.0;
  double speed_mps = 1.0;
  StepTime rule = StepTime::Distance;

  /// Duration of a step along `heading` [s].
  double seconds(int heading) const {
    return rule == StepTime::Uniform ? cell_size_m / speed_mps
                                     : stepLength(heading, cell_size_m) / speed_mps;
  }
};

/// The pose after one step with `turn`: heading first turns, then the UAV moves to the
/// neighbouring cell along the new heading, taking timing.seconds(new heading).
inline Pose stepPose(const Pose& pose, Turn turn, const StepTiming& timing) {
  Pose next;
  next.heading = turnedHeading(pose.heading, turn);
  next.cell = {pose.cell.row + kHeadingDRow[next.heading],
               pose.cell.col + kHeadingDCol[next.heading]};
  next.time_s = pose.time_s + timing.seconds(next.heading);
  return next;
}

}  // namespace deroa::planner
