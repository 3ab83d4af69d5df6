// SPDX-License-Identifier: MIT
#include "deroa/planner/simplify.hpp"

#include <gtest/gtest.h>

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

std::vector<TrackPoint> trackFrom(const geometry::GridSpec& spec,
                                  Pose p,
                                  const std::vector<Turn>& turns) {
  std::vector<TrackPoint> t{{p.cell, p.heading, p.time_s, geometry::cellCenter(spec, p.cell)}};
  for (Turn turn : turns) {
    p = stepPose(p, turn, spec.cell_size, 20.0);
    t.push_back({p.cell, p.heading, p.time_s, geometry::cellCenter(spec, p.cell)});
  }
  return t;
}

TEST(PlannerSimplify, StraightTrackKeepsOnlyEnds) {
  const auto spec = test::makeSpec(20, 20);
  const geometry::Raster<std::uint8_t> free(spec, 0);
  const auto t = trackFrom(spec, Pose{{15, 5}, 0, 0.0}, {0, 0, 0, 0, 0});
  const auto s = simplifyTrack(t, free, {});
  ASSERT_EQ(s.waypoints.size(), 2U);
  EXPECT_EQ(s.waypoints.front().cell, t.front().cell);
  EXPECT_EQ(s.waypoints.back().cell, t.back().cell);
  EXPECT_EQ(s.turns_before, 0);
  EXPECT_EQ(s.turns_after, 0);
}

TEST(PlannerSimplify, WaypointsAtInflectionPoints) {
  const auto spec = test::makeSpec(20, 20);
  const geometry::Raster<std::uint8_t> free(spec, 0);
  // North 3, then two right turns (to E) with long legs: no zig-zag, every turn kept.
  const auto t = trackFrom(spec, Pose{{15, 5}, 0, 0.0}, {0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0});
  const auto s = simplifyTrack(t, free, {});
  EXPECT_EQ(s.turns_before, 2);
  EXPECT_EQ(s.turns_after, 2);
  ASSERT_EQ(s.waypoints.size(), 4U);
  EXPECT_EQ(s.waypoints[1].cell, t[3].cell);
  EXPECT_EQ(s.waypoints[2].cell, t[8].cell);
}

TEST(PlannerSimplify, ZigZagMergedWhenClearButKeptNextToObstacles) {
  const auto spec = test::makeSpec(20, 20);
  geometry::Raster<std::uint8_t> mask(spec, 0);
  // North, jog right one cell (NE then N), north again: a zig-zag of 2 turns 1 step apart.
  const std::vector<Turn> turns{0, 0, 0, 0, 1, -1, 0, 0, 0, 0};
  const auto t = trackFrom(spec, Pose{{16, 5}, 0, 0.0}, turns);
  const auto s = simplifyTrack(t, mask, {});
  EXPECT_EQ(s.turns_before, 2);
  EXPECT_EQ(s.turns_after, 0);
  ASSERT_EQ(s.waypoints.size(), 2U);

  // Track: (16,5) north to (12,5), NE to (11,6), north to (6,6). The shortcut from the
  // centre of (16,5) to that of (6,6) crosses cell (11,5), which the track never enters.
  mask(11, 5) = 1;
  const auto blocked = simplifyTrack(t, mask, {});
  EXPECT_EQ(blocked.turns_after, 2);
  EXPECT_EQ(blocked.waypoints.size(), 4U);

  // The same blocked by a polygon only (mask clear): the CGAL check. In cell units the line is
  // x = 5.5 + (16.5 − y)/10 (x = col, y = row); the box x∈[5.9,5.99], y∈[11.6,11.99] meets it.
  const geometry::Raster<std::uint8_t> clear(spec, 0);
  auto world = [&](double col_units, double row_units) {
    return Eigen::Vector2d(spec.origin.x() + col_units * spec.cell_size,
                           spec.origin.y() - row_units * spec.cell_size);
  };
  geometry::Polygon poly;
  poly.outer = {world(5.9, 11.99), world(5.99, 11.99), world(5.99, 11.6), world(5.9, 11.6)};
  ASSERT_FALSE(geometry::segmentIsClear({poly}, t.front().xy, t.back().xy));
  EXPECT_EQ(simplifyTrack(t, clear, {poly}).turns_after, 2);
  // A polygon far from the line does not block.
  geometry::Polygon far;
  far.outer = {world(15, 3), world(16, 3), world(16, 2), world(15, 2)};
  EXPECT_EQ(simplifyTrack(t, clear, {far}).turns_after, 0);
}

TEST(PlannerSimplify, LongJogsAreNotMerged) {
  const auto spec = test::makeSpec(30, 30);
  const geometry::Raster<std::uint8_t> free(spec, 0);
  // NE for 5 steps between opposite turns: longer than max_zigzag_steps = 3.
  const auto t = trackFrom(spec, Pose{{25, 5}, 0, 0.0}, {0, 0, 1, 0, 0, 0, 0, -1, 0, 0});
  EXPECT_EQ(simplifyTrack(t, free, {}, 3).turns_after, 2);
  EXPECT_EQ(simplifyTrack(t, free, {}, 6).turns_after, 0);
}

}  // namespace
}  // namespace deroa::planner
