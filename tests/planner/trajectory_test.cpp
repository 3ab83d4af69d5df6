// SPDX-License-Identifier: MIT
#include "deroa/planner/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "deroa/planner/rng.hpp"

namespace deroa::planner {
namespace {

TimedPath randomPath(Rng& rng, double t0, int n) {
  TimedPath p;
  double t = t0;
  double x = uniform01(rng) * 10000;
  double y = uniform01(rng) * 10000;
  for (int i = 0; i < n; ++i) {
    p.push_back({t, x, y});
    t += 10 + 50 * uniform01(rng);
    x += (uniform01(rng) - 0.5) * 2000;
    y += (uniform01(rng) - 0.5) * 2000;
  }
  return p;
}

double sampledMin(const TimedPoint& a0, const TimedPoint& a1, const TimedPath& b) {
  double best = std::numeric_limits<double>::infinity();
  const int n = 20000;
  for (int i = 0; i <= n; ++i) {
    const double w = static_cast<double>(i) / n;
    const double t = a0.t + w * (a1.t - a0.t);
    const Eigen::Vector2d pa(a0.x + w * (a1.x - a0.x), a0.y + w * (a1.y - a0.y));
    best = std::min(best, (pa - positionAt(b, t)).norm());
  }
  return best;
}

TEST(PlannerTrajectory, PositionAtInterpolatesAndHolds) {
  const TimedPath p{{0, 0, 0}, {10, 100, 0}, {20, 100, 50}};
  EXPECT_TRUE(positionAt(p, -5).isApprox(Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(positionAt(p, 5).isApprox(Eigen::Vector2d(50, 0)));
  EXPECT_TRUE(positionAt(p, 15).isApprox(Eigen::Vector2d(100, 25)));
  EXPECT_TRUE(positionAt(p, 99).isApprox(Eigen::Vector2d(100, 50)));
}

TEST(PlannerTrajectory, SegmentMinDistanceMatchesDenseSampling) {
  Rng rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    const TimedPath b = randomPath(rng, 100 * uniform01(rng), 2 + uniformIndex(rng, 8));
    const double ta = 50 + 200 * uniform01(rng);
    const TimedPoint a0{ta, 5000 * uniform01(rng) + 2500, 5000 * uniform01(rng) + 2500};
    const TimedPoint a1{ta + 5 + 80 * uniform01(rng), a0.x + 1000, a0.y - 700};
    int cursor = 0;
    double end_d = 0;
    const double d = segmentMinDistance(a0, a1, b, cursor, &end_d);
    const double ref = sampledMin(a0, a1, b);
    EXPECT_LE(d, ref + 1e-6);
    EXPECT_NEAR(d, ref, 1.0);  // sampling resolution
    EXPECT_NEAR(end_d, (Eigen::Vector2d(a1.x, a1.y) - positionAt(b, a1.t)).norm(), 1e-6);
    // A stale cursor from another query must not change the answer.
    int far_cursor = static_cast<int>(b.size()) - 1;
    EXPECT_NEAR(segmentMinDistance(a0, a1, b, far_cursor), d, 1e-9);
  }
}

// The reward asks for the (squared) distance at a step's end alone and trusts it to be the
// walk's own end distance to the last bit (S2 compares it with d_2), also when the step ends
// exactly on a breakpoint of b or outside b's times.
TEST(PlannerTrajectory, SegmentEndDistanceIsTheWalksEndDistanceBitForBit) {
  Rng rng(17);
  for (int trial = 0; trial < 2000; ++trial) {
    const TimedPath b = randomPath(rng, 100 * uniform01(rng), 1 + uniformIndex(rng, 8));
    const TimedPoint& knot =
        b[static_cast<std::size_t>(uniformIndex(rng, static_cast<int>(b.size())))];
    const double ta = trial % 3 == 0 ? knot.t - 20 * uniform01(rng) : 400 * uniform01(rng);
    const double tb = trial % 4 == 0 ? knot.t : ta + 1 + 80 * uniform01(rng);
    const TimedPoint a0{ta, 5000 * uniform01(rng), 5000 * uniform01(rng)};
    const TimedPoint a1{std::max(tb, ta + 0.5), a0.x + 1000, a0.y - 700};
    int walk_cursor = uniformIndex(rng, static_cast<int>(b.size()));
    int end_cursor = walk_cursor;
    double walk_end = 0;
    segmentMinDistance(a0, a1, b, walk_cursor, &walk_end);
    EXPECT_EQ(std::sqrt(segmentEndDistanceSquared(a0, a1, b, end_cursor)), walk_end)
        << "trial " << trial;
    EXPECT_EQ(end_cursor, walk_cursor);
  }
  int cursor = 0;
  EXPECT_TRUE(std::isinf(segmentEndDistanceSquared({0, 0, 0}, {1, 1, 1}, {}, cursor)));
}

TEST(PlannerTrajectory, PathMinDistanceMatchesSampling) {
  Rng rng(9);
  for (int trial = 0; trial < 100; ++trial) {
    const TimedPath a = randomPath(rng, 0, 6);
    const TimedPath b = randomPath(rng, 30, 6);
    const double d = pathMinDistance(a, b);
    const double t0 = std::max(a.front().t, b.front().t);
    const double t1 = std::min(a.back().t, b.back().t);
    if (t0 > t1) {
      EXPECT_TRUE(std::isinf(d));
      continue;
    }
    double ref = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 20000; ++i) {
      const double t = t0 + (t1 - t0) * i / 20000.0;
      ref = std::min(ref, (positionAt(a, t) - positionAt(b, t)).norm());
    }
    EXPECT_LE(d, ref + 1e-6);
    EXPECT_NEAR(d, ref, 2.0);
  }
}

}  // namespace
}  // namespace deroa::planner
