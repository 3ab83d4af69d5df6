// SPDX-License-Identifier: MIT
#include "deroa/planner/simplify.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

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

// attachGround against a naive reference: the highest ground under 2000 evenly spaced points
// of each leg never exceeds leg_max_ground_m (those points lie in the supercover), and
// leg_max_ground_m is the ground of a cell within one cell of the leg.
TEST(PlannerSimplify, GroundUnderLegsMatchesDenseSampling) {
  const auto spec = test::makeSpec(30, 40, 100.0);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> height(0.0F, 3000.0F);
  geometry::Raster<float> elevation(spec, 0.0F);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) elevation(r, c) = height(rng);
  }
  elevation(3, 3) = std::numeric_limits<float>::quiet_NaN();  // nodata is skipped
  std::uniform_int_distribution<int> row(0, spec.rows - 1), col(0, spec.cols - 1);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Waypoint> w(3);
    for (auto& p : w) {
      p.cell = {row(rng), col(rng)};
      p.xy = geometry::cellCenter(spec, p.cell);
    }
    attachGround(w, elevation);
    for (std::size_t k = 0; k < w.size(); ++k) {
      const float g = elevation(w[k].cell);
      EXPECT_EQ(w[k].ground_m.has_value(), !std::isnan(g));
      if (k + 1 == w.size()) {
        EXPECT_FALSE(w[k].leg_max_ground_m) << "the last waypoint has no leg";
        continue;
      }
      ASSERT_TRUE(w[k].leg_max_ground_m);
      double sampled = -1.0, near = -1.0;
      for (int i = 0; i <= 2000; ++i) {
        const Eigen::Vector2d q = w[k].xy + (w[k + 1].xy - w[k].xy) * (i / 2000.0);
        const geometry::Cell cell = *geometry::cellAt(spec, q);
        if (!std::isnan(elevation(cell))) sampled = std::max(sampled, double(elevation(cell)));
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) {
            const geometry::Cell n{cell.row + dr, cell.col + dc};
            if (spec.contains(n) && !std::isnan(elevation(n))) {
              near = std::max(near, double(elevation(n)));
            }
          }
        }
      }
      EXPECT_GE(*w[k].leg_max_ground_m, sampled);
      EXPECT_LE(*w[k].leg_max_ground_m, near);
    }
  }
  std::vector<Waypoint> none(2);
  attachGround(none, geometry::Raster<float>());
  EXPECT_FALSE(none[0].ground_m || none[0].leg_max_ground_m) << "no DEM: nothing attached";
}

}  // namespace
}  // namespace deroa::planner
