// SPDX-License-Identifier: MIT
#include "deroa/planner/simplify.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

std::vector<TrackPoint> trackFrom(const geometry::GridSpec& spec, Pose p,
                                  const std::vector<Turn>& turns) {
  std::vector<TrackPoint> t{{p.cell, p.heading, p.time_s, geometry::cellCenter(spec, p.cell)}};
  for (Turn turn : turns) {
    p = stepPose(p, turn, {spec.cell_size, 20.0});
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

TEST(PlannerSimplify, ReversalAndRightAngleStayWaypoints) {
  const auto spec = test::makeSpec(20, 20);
  const geometry::Raster<std::uint8_t> free(spec, 0);
  // North 4, back south 2 (a reversal), then east 3 (a 90° turn).
  const auto t = trackFrom(spec, Pose{{15, 5}, 0, 0.0}, {0, 0, 0, 0, 4, 0, -2, 0, 0});
  const auto s = simplifyTrack(t, free, {});
  EXPECT_EQ(s.turns_before, 2);
  EXPECT_EQ(s.turns_after, 2);
  ASSERT_EQ(s.waypoints.size(), 4U);
  EXPECT_EQ(s.waypoints[1].cell, t[4].cell);
  EXPECT_EQ(s.waypoints[2].cell, t[6].cell);
  EXPECT_EQ(s.waypoints[3].cell, t.back().cell);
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

// ---------------------------------------------------------------------------------------------
// Terrain following

/// A smooth random DEM whose 8-neighbour cells differ by at most `max_step` [m].
geometry::Raster<float> gentleDem(const geometry::GridSpec& spec, double max_step,
                                  std::mt19937_64& rng) {
  std::uniform_real_distribution<double> phase(0.0, 6.3), freq(0.05, 0.6);
  const double fr1 = freq(rng), fc1 = freq(rng), fr2 = freq(rng), fc2 = freq(rng);
  const double p1 = phase(rng), p2 = phase(rng);
  geometry::Raster<float> z(spec, 0.0F);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      z(r, c) = static_cast<float>(std::sin(fr1 * r + p1) * std::cos(fc1 * c) +
                                   0.5 * std::sin(fr2 * r + fc2 * c + p2));
    }
  }
  double steepest = 0.0;
  for (int r = 0; r + 1 < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      for (int dc = -1; dc <= 1; ++dc) {
        if (c + dc < 0 || c + dc >= spec.cols) continue;
        steepest = std::max(steepest, double(std::abs(z(r, c) - z(r + 1, c + dc))));
      }
      if (c + 1 < spec.cols) steepest = std::max(steepest, double(std::abs(z(r, c) - z(r, c + 1))));
    }
  }
  const double scale = 0.999 * max_step / steepest;
  z.mat().forEach([&](float& v, const int*) { v = static_cast<float>(1500.0 + scale * v); });
  return z;
}

/// The altitudes an exporter flies (h above the highest ground of both legs at each waypoint).
std::vector<double> flownAltitudes(const std::vector<Waypoint>& w, double h) {
  std::vector<double> alt(w.size());
  for (std::size_t k = 0; k < w.size(); ++k) {
    double g = w[k].ground_m.value_or(-1e9);
    if (w[k].leg_max_ground_m) g = std::max(g, *w[k].leg_max_ground_m);
    if (k > 0 && w[k - 1].leg_max_ground_m) g = std::max(g, *w[k - 1].leg_max_ground_m);
    alt[k] = h + g;
  }
  return alt;
}

std::vector<Waypoint> randomLegs(const geometry::GridSpec& spec, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> row(0, spec.rows - 1), col(0, spec.cols - 1), count(2, 5);
  std::vector<Waypoint> w(static_cast<std::size_t>(count(rng)));
  for (std::size_t k = 0; k < w.size(); ++k) {
    w[k].cell = {row(rng), col(rng)};
    w[k].xy = geometry::cellCenter(spec, w[k].cell);
    w[k].time_s = 100.0 * static_cast<double>(k);
    w[k].track_index = static_cast<int>(10 * k);
  }
  return w;
}

// Against dense sampling of the flown legs: with neighbouring cells at most tolerance / 2 apart,
// every point of every leg is between h and h + tolerance above the ground under it.
TEST(PlannerTerrainFollowing, RandomLegsStayWithinTheToleranceAboveTheGround) {
  const auto spec = test::makeSpec(40, 50, 100.0);
  std::mt19937_64 rng(5);
  const double h = 250.0;
  int added = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const double tolerance = std::uniform_real_distribution<double>(10.0, 200.0)(rng);
    const geometry::Raster<float> dem = gentleDem(spec, tolerance / 2.0, rng);
    const std::vector<Waypoint> original = randomLegs(spec, rng);
    std::vector<Waypoint> w = original;
    followTerrain(w, dem, tolerance);
    attachGround(w, dem);
    // The original waypoints are kept in order; added ones lie on their leg, in time order.
    std::size_t next = 0;
    for (std::size_t k = 0; k < w.size(); ++k) {
      if (!w[k].terrain_following) {
        ASSERT_LT(next, original.size());
        EXPECT_EQ(w[k].xy, original[next].xy);
        ++next;
        continue;
      }
      ASSERT_GT(next, 0u);
      ASSERT_LT(next, original.size());
      const Eigen::Vector2d a = original[next - 1].xy, b = original[next].xy;
      const Eigen::Vector2d d = b - a, p = w[k].xy - a;
      EXPECT_NEAR(d.x() * p.y() - d.y() * p.x(), 0.0, 1e-6 * d.squaredNorm()) << "off the leg";
      EXPECT_GT(w[k].time_s, w[k - 1].time_s);
      EXPECT_EQ(w[k].track_index, original[next - 1].track_index);
    }
    EXPECT_EQ(next, original.size());
    added += static_cast<int>(w.size() - original.size());
    const std::vector<double> alt = flownAltitudes(w, h);
    for (std::size_t k = 0; k + 1 < w.size(); ++k) {
      for (int i = 0; i <= 400; ++i) {
        const double t = i / 400.0;
        const Eigen::Vector2d q = w[k].xy + (w[k + 1].xy - w[k].xy) * t;
        const double above = alt[k] + (alt[k + 1] - alt[k]) * t - dem(*geometry::cellAt(spec, q));
        ASSERT_GE(above, h - 1e-3) << "trial " << trial << " leg " << k;
        ASSERT_LE(above, h + tolerance + 1e-3) << "trial " << trial << " leg " << k;
      }
    }
  }
  EXPECT_GT(added, 150) << "the terrain should have needed waypoints";
}

/// Naive reference: highest minus lowest ground of the cells the segment a→b passes through
/// (a chord longer than a micrometre), every cell of the grid clipped by the slab method.
double passedGroundSpread(const geometry::Raster<float>& dem, const Eigen::Vector2d& a,
                          const Eigen::Vector2d& b) {
  const geometry::GridSpec& spec = dem.spec();
  double lo = INFINITY, hi = -INFINITY;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const Eigen::Vector2d centre = geometry::cellCenter(spec, {r, c});
      double t0 = 0.0, t1 = 1.0;
      for (int axis = 0; axis < 2; ++axis) {
        const double d = b[axis] - a[axis];
        const double lo_edge = centre[axis] - spec.cell_size / 2,
                     hi_edge = centre[axis] + spec.cell_size / 2;
        if (d == 0.0) {
          if (a[axis] < lo_edge || a[axis] > hi_edge) t1 = -1.0;
          continue;
        }
        const double e = (lo_edge - a[axis]) / d, f = (hi_edge - a[axis]) / d;
        t0 = std::max(t0, std::min(e, f));
        t1 = std::min(t1, std::max(e, f));
      }
      if ((t1 - t0) * (b - a).norm() > 1e-6) {
        lo = std::min(lo, double(dem(r, c)));
        hi = std::max(hi, double(dem(r, c)));
      }
    }
  }
  return hi - lo;
}

// Split only where needed: joining the two legs at any added waypoint would pass through ground
// spanning more than tolerance / 2; no tolerance or no DEM adds nothing.
TEST(PlannerTerrainFollowing, LegsAreSplitOnlyWhereKeepingThemWholeBreaksTheTolerance) {
  const auto spec = test::makeSpec(40, 50, 100.0);
  std::mt19937_64 rng(9);
  int added = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const double tolerance = std::uniform_real_distribution<double>(10.0, 200.0)(rng);
    const geometry::Raster<float> dem = gentleDem(spec, tolerance, rng);  // steeper than needed
    std::vector<Waypoint> w = randomLegs(spec, rng);
    const std::size_t before = w.size();
    std::vector<Waypoint> unchanged = w;
    followTerrain(unchanged, dem, 0.0);
    EXPECT_EQ(unchanged.size(), before);
    followTerrain(unchanged, geometry::Raster<float>(), tolerance);
    EXPECT_EQ(unchanged.size(), before);
    followTerrain(w, dem, tolerance);
    for (std::size_t k = 1; k + 1 < w.size(); ++k) {
      if (!w[k].terrain_following) continue;
      ++added;
      const double spread = passedGroundSpread(dem, w[k - 1].xy, w[k + 1].xy);
      EXPECT_GT(spread, tolerance / 2.0)
          << "trial " << trial << ": waypoint " << k << " was not needed";
    }
  }
  EXPECT_GT(added, 100) << "the terrain should have needed waypoints";
}

// On rough ground (cliffs between neighbouring cells) the tolerance cannot hold, but every
// straight leg still clears the ground it crosses by h.
TEST(PlannerTerrainFollowing, RoughGroundStillClearsEveryLegByTheAltitude) {
  const auto spec = test::makeSpec(30, 30, 100.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> height(0.0F, 3000.0F);
  geometry::Raster<float> dem(spec, 0.0F);
  dem.mat().forEach([&](float& v, const int*) { v = height(rng); });
  dem(4, 4) = std::numeric_limits<float>::quiet_NaN();
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<Waypoint> w = randomLegs(spec, rng);
    followTerrain(w, dem, 50.0);
    attachGround(w, dem);
    const std::vector<double> alt = flownAltitudes(w, 100.0);
    for (std::size_t k = 0; k + 1 < w.size(); ++k) {
      for (int i = 0; i <= 200; ++i) {
        const double t = i / 200.0;
        const geometry::Cell c = *geometry::cellAt(spec, w[k].xy + (w[k + 1].xy - w[k].xy) * t);
        if (std::isnan(dem(c))) continue;
        ASSERT_GE(alt[k] + (alt[k + 1] - alt[k]) * t - dem(c), 100.0 - 1e-3);
      }
    }
  }
}

}  // namespace
}  // namespace deroa::planner
