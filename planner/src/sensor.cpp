// SPDX-License-Identifier: MIT
#include "deroa/planner/sensor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace deroa::planner {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
// Centres exactly on the boundary count as inside; this absorbs rounding in a·a.
constexpr double kBoundaryTolerance = 1e-9;
}  // namespace

FootprintShape footprintFromOptics(double altitude_m, double half_angle_deg, double tilt_deg) {
  const double theta = half_angle_deg * kDeg;
  const double alpha = std::abs(tilt_deg) * kDeg;
  if (theta + alpha >= 0.5 * kPi) {
    throw std::invalid_argument("half-angle + tilt must be below 90 degrees, found " +
                                std::to_string(half_angle_deg + std::abs(tilt_deg)));
  }
  FootprintShape shape;
  shape.semi_minor_m = altitude_m * std::tan(theta);
  shape.semi_major_m = altitude_m * std::tan(theta + alpha);
  shape.height_m = altitude_m;
  return shape;
}

bool offsetInFootprint(const FootprintShape& shape, double cell_size_m, int heading,
                       Offset offset) {
  if (offset.drow == 0 && offset.dcol == 0) {
    return true;
  }
  const double a = shape.semi_major_m;
  const double b = shape.semi_minor_m;
  if (a <= 0.0 || b <= 0.0) {
    return false;
  }
  const double x = offset.dcol * cell_size_m;   // east
  const double y = -offset.drow * cell_size_m;  // north
  double ux = 0.0;
  double uy = 0.0;
  headingUnit(heading, ux, uy);
  const double along = x * ux + y * uy;
  const double across = -x * uy + y * ux;
  return (along * along) / (a * a) + (across * across) / (b * b) <= 1.0 + kBoundaryTolerance;
}

FootprintTables::FootprintTables(const FootprintShape& shape, double cell_size_m, TurnSet turns)
    : shape_(shape), cell_size_m_(cell_size_m), turns_(turns) {
  const int reach =
      static_cast<int>(std::ceil(std::max(shape.semi_major_m, shape.semi_minor_m) / cell_size_m)) +
      1;
  for (int h = 0; h < kHeadingCount; ++h) {
    for (int dr = -reach; dr <= reach; ++dr) {
      for (int dc = -reach; dc <= reach; ++dc) {
        if (offsetInFootprint(shape, cell_size_m, h, {dr, dc})) {
          footprint_[h].push_back({dr, dc});
          max_reach_m_ = std::max(max_reach_m_, cell_size_m * std::hypot(dr, dc));
        }
      }
    }
    max_footprint_ = std::max(max_footprint_, static_cast<int>(footprint_[h].size()));
  }
  for (int h = 0; h < kHeadingCount; ++h) {
    const auto& before = footprint_[h];  // sorted (row-major generation order)
    for (const Turn turn : turns_) {
      const int h2 = turnedHeading(h, turn);
      const Offset move{kHeadingDRow[h2], kHeadingDCol[h2]};
      auto& lead = leading_[h][h2];
      for (const Offset o : footprint_[h2]) {
        // Offset relative to the old cell: o + move.
        const Offset old_frame{o.drow + move.drow, o.dcol + move.dcol};
        if (!std::binary_search(before.begin(), before.end(), old_frame)) {
          lead.push_back(o);
        }
      }
      max_leading_ = std::max(max_leading_, static_cast<int>(lead.size()));
    }
  }
}

}  // namespace deroa::planner
