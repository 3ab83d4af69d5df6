// SPDX-License-Identifier: MIT
#include "deroa/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"

#include "test_geometry.hpp"
#include "test_support.hpp"

namespace deroa::geometry {
namespace {

Ring square(double x0, double y0, double side) {
  return {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
}

std::vector<Ring> ringsOf(const Polygon& p) {
  std::vector<Ring> rings{p.outer};
  for (const auto& h : p.holes) rings.push_back(h);
  return rings;
}

bool insideAny(const std::vector<Polygon>& polygons, const Eigen::Vector2d& pt) {
  for (const auto& p : polygons) {
    if (test::insideEvenOdd(ringsOf(p), pt)) return true;
  }
  return false;
}

void expectInputErrorNaming(const Polygon& polygon, const std::string& source) {
  try {
    validatedPolygon(polygon, source);
    ADD_FAILURE() << "no InputError for a bad polygon";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(source), std::string::npos) << e.what();
  }
}

// ---- validatedPolygon -------------------------------------------------------------------

TEST(ValidatedPolygon, RejectsSelfIntersectingBowTie) {
  Polygon bowtie{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}, {}};
  expectInputErrorNaming(bowtie, "zones.geojson: feature 3");
}

TEST(ValidatedPolygon, RejectsFewerThanThreeVertices) {
  expectInputErrorNaming(Polygon{{{0, 0}, {1, 1}}, {}}, "two.geojson");
  // Three vertices of which the last repeats the first: two distinct.
  expectInputErrorNaming(Polygon{{{0, 0}, {1, 0}, {0, 0}}, {}}, "closed-two.geojson");
  expectInputErrorNaming(Polygon{{}, {}}, "empty.geojson");
}

TEST(ValidatedPolygon, RejectsZeroArea) {
  expectInputErrorNaming(Polygon{{{0, 0}, {1, 0}, {2, 0}}, {}}, "flat.geojson");
  expectInputErrorNaming(Polygon{{{0, 0}, {1, 1}, {2, 2}, {1, 1}}, {}}, "needle.geojson");
}

TEST(ValidatedPolygon, RejectsNaNAndInfiniteCoordinates) {
  expectInputErrorNaming(Polygon{{{0, 0}, {std::nan(""), 1}, {1, 1}}, {}}, "nan.geojson");
  expectInputErrorNaming(
      Polygon{{{0, 0}, {1, std::numeric_limits<double>::infinity()}, {1, 1}}, {}}, "inf.geojson");
  // A bad hole is reported too.
  Polygon with_bad_hole{square(0, 0, 10), {{{2, 2}, {std::nan(""), 3}, {3, 3}}}};
  expectInputErrorNaming(with_bad_hole, "hole.geojson");
}

TEST(ValidatedPolygon, OrientsOuterCounterClockwiseAndHolesClockwise) {
  Ring outer_cw = square(0, 0, 10);
  std::reverse(outer_cw.begin(), outer_cw.end());
  Ring hole_ccw = square(3, 3, 2);
  ASSERT_LT(test::signedArea(outer_cw), 0);
  ASSERT_GT(test::signedArea(hole_ccw), 0);
  const Polygon p = validatedPolygon({outer_cw, {hole_ccw}}, "x");
  EXPECT_GT(test::signedArea(p.outer), 0);
  ASSERT_EQ(p.holes.size(), 1u);
  EXPECT_LT(test::signedArea(p.holes[0]), 0);
  EXPECT_DOUBLE_EQ(area(p), 100.0 - 4.0);

  // Already well oriented: unchanged. A repeated closing vertex is dropped.
  Ring closed = square(0, 0, 1);
  closed.push_back(closed.front());
  const Polygon q = validatedPolygon({closed, {}}, "y");
  EXPECT_EQ(q.outer, square(0, 0, 1));
}

// ---- rasterizePolygons vs brute force ---------------------------------------------------

// A random star-shaped polygon around `centre` (simple because the vertex angles increase),
// optionally with a star-shaped hole well inside it.
Polygon randomStarPolygon(std::mt19937_64& rng, const Eigen::Vector2d& centre, double r_min,
                          double r_max, bool with_hole) {
  Polygon p;
  const int n = test::uniformInt(rng, 5, 16);
  // Stratified angles: every gap is below 2·2π/n < π, so the centre lies inside.
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) angles.push_back(2 * M_PI * (i + test::uniform(rng, 0.05, 0.95)) / n);
  for (double a : angles) {
    const double r = test::uniform(rng, r_min, r_max);
    p.outer.push_back(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  if (with_hole) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.outer.size(); ++i) {
      d = std::min(
          d, test::pointSegmentDistance(centre, p.outer[i], p.outer[(i + 1) % p.outer.size()]));
    }
    Ring hole;
    const int m = test::uniformInt(rng, 3, 9);
    for (int i = 0; i < m; ++i) {
      const double a = 2 * M_PI * (i + test::uniform(rng, 0.1, 0.9)) / m;
      const double r = test::uniform(rng, 0.3, 0.8) * d;
      hole.push_back(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    p.holes.push_back(hole);
  }
  return p;
}

// Does the closed square of cell (r,c), grown by tol, meet the closed polygon set?
bool squareMeets(const GridSpec& spec, const std::vector<Polygon>& polygons, int r, int c,
                 double tol) {
  const double s = spec.cell_size;
  const double x0 = spec.origin.x() + c * s - tol, x1 = spec.origin.x() + (c + 1) * s + tol;
  const double y1 = spec.origin.y() - r * s + tol, y0 = spec.origin.y() - (r + 1) * s - tol;
  for (const auto& p : polygons) {
    for (const auto& ring : ringsOf(p)) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        // A boundary edge (or a vertex) inside the square.
        if (test::clipSegment(ring[i], ring[(i + 1) % ring.size()], x0, x1, y0, y1)) return true;
      }
    }
  }
  // No boundary meets the square: it lies wholly inside or wholly outside; test its centre.
  return insideAny(polygons, {(x0 + x1) / 2, (y0 + y1) / 2});
}

TEST(RasterizePolygons, MatchesBruteForceOnRandomStarPolygons) {
  GridSpec spec;
  spec.origin = {100.25, 200.75};
  spec.cell_size = 1.7;
  spec.rows = 40;
  spec.cols = 50;
  std::mt19937_64 rng(42);
  int marked_total = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<Polygon> polygons;
    const int count = test::uniformInt(rng, 1, 3);
    for (int k = 0; k < count; ++k) {
      const Eigen::Vector2d centre{test::uniform(rng, spec.minX() - 5, spec.maxX() + 5),
                                   test::uniform(rng, spec.minY() - 5, spec.maxY() + 5)};
      const bool tiny = trial % 7 == 0;  // within about one cell
      const double r_max = tiny ? test::uniform(rng, 0.3, 1.2) : test::uniform(rng, 4, 30);
      polygons.push_back(validatedPolygon(
          randomStarPolygon(rng, centre, 0.3 * r_max, r_max, !tiny && trial % 2 == 0), "random"));
    }
    const auto mask = rasterizePolygons(spec, polygons);
    ASSERT_EQ(mask.rows(), spec.rows);
    ASSERT_EQ(mask.cols(), spec.cols);
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) {
        const bool loose = squareMeets(spec, polygons, r, c, 1e-9);
        const bool tight = squareMeets(spec, polygons, r, c, -1e-9);
        if (loose != tight) continue;  // a boundary grazes the square: either answer is fine
        ASSERT_EQ(mask(r, c) != 0, loose)
            << "trial " << trial << ", cell (" << r << "," << c << "): mask " << int(mask(r, c))
            << ", brute force " << loose;
        marked_total += loose;
      }
    }
  }
  EXPECT_GT(marked_total, 1000);  // the trials did mark cells
}

TEST(RasterizePolygons, EmptyListMarksNothingAndCoveringPolygonMarksAll) {
  GridSpec spec;
  spec.origin = {0, 10};
  spec.cell_size = 1;
  spec.rows = 10;
  spec.cols = 10;
  EXPECT_EQ(cv::countNonZero(rasterizePolygons(spec, {}).mat()), 0);
  const auto all = rasterizePolygons(spec, {validatedPolygon({square(-1, -1, 12), {}}, "x")});
  EXPECT_EQ(cv::countNonZero(all.mat()), 100);
}

// ---- bufferedUnion ----------------------------------------------------------------------

TEST(BufferedUnion, SquareBufferAreaAndCoverage) {
  const double a = 100.0, d = 10.0;
  const Polygon sq = validatedPolygon({square(-a / 2, -a / 2, a), {}}, "sq");
  const auto result = bufferedUnion({sq}, d);
  ASSERT_EQ(result.size(), 1u);
  double total = 0;
  for (const auto& p : result) total += area(p);
  const double exact = (a + 2 * d) * (a + 2 * d) - (4 - M_PI) * d * d;
  EXPECT_GE(total, exact);
  EXPECT_LE(total, exact * 1.015);

  // Every point within d of the square lies inside the buffer; points clearly farther do not.
  std::mt19937_64 rng(7);
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector2d p{test::uniform(rng, -a / 2 - 2 * d, a / 2 + 2 * d),
                            test::uniform(rng, -a / 2 - 2 * d, a / 2 + 2 * d)};
    const double dx = std::max(0.0, std::abs(p.x()) - a / 2);
    const double dy = std::max(0.0, std::abs(p.y()) - a / 2);
    const double dist = std::hypot(dx, dy);
    if (dist <= d * (1 - 1e-9)) {
      ASSERT_TRUE(insideAny(result, p)) << "point at distance " << dist << " outside the buffer";
    } else if (dist > d * 1.01) {  // the 32-gon reaches at most d / cos(π/32) ≈ 1.0048 d
      ASSERT_FALSE(insideAny(result, p)) << "point at distance " << dist << " inside the buffer";
    }
  }
  // Points exactly at distance d·(1 − 1e-9) around the corners and sides.
  for (int k = 0; k < 720; ++k) {
    const double t = 2 * M_PI * k / 720;
    const Eigen::Vector2d corner{std::copysign(a / 2, std::cos(t)),
                                 std::copysign(a / 2, std::sin(t))};
    const Eigen::Vector2d p = corner + d * (1 - 1e-9) * Eigen::Vector2d(std::cos(t), std::sin(t));
    ASSERT_TRUE(insideAny(result, p)) << "angle " << t;
  }
}

TEST(BufferedUnion, OverlappingSquaresUnionWithoutBuffer) {
  const Polygon a = validatedPolygon({square(0, 0, 10), {}}, "a");
  const Polygon b = validatedPolygon({square(5, 5, 10), {}}, "b");
  const auto merged = bufferedUnion({a, b}, 0.0);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_NEAR(area(merged[0]), 175.0, 1e-9);
  EXPECT_TRUE(insideAny(merged, {12, 12}));
  EXPECT_TRUE(insideAny(merged, {2, 2}));
  EXPECT_FALSE(insideAny(merged, {12, 2}));

  const Polygon far = validatedPolygon({square(50, 50, 10), {}}, "c");
  const auto apart = bufferedUnion({a, far}, 0.0);
  ASSERT_EQ(apart.size(), 2u);
  EXPECT_NEAR(area(apart[0]) + area(apart[1]), 200.0, 1e-9);
}

TEST(BufferedUnion, HoleShrinksByTheBuffer) {
  Ring hole = square(30, 30, 40);
  std::reverse(hole.begin(), hole.end());
  const Polygon frame = validatedPolygon({square(0, 0, 100), {hole}}, "frame");
  const auto grown = bufferedUnion({frame}, 5.0);
  ASSERT_EQ(grown.size(), 1u);
  ASSERT_EQ(grown[0].holes.size(), 1u);
  // The hole becomes (at most) a 30 × 30 square with its corners kept square: area ≤ 900.
  const double hole_area = std::abs(test::signedArea(grown[0].holes[0]));
  EXPECT_LE(hole_area, 900.0 + 1e-6);
  EXPECT_GE(hole_area, 900.0 * 0.97);
  EXPECT_TRUE(insideAny(grown, {33, 50}));   // 3 m into the old hole: now covered
  EXPECT_FALSE(insideAny(grown, {50, 50}));  // hole centre still free
}

// ---- segmentIsClear / segmentClearance --------------------------------------------------

class SegmentQueries : public ::testing::Test {
 protected:
  void SetUp() override {
    Ring hole = square(4, 4, 2);
    std::reverse(hole.begin(), hole.end());
    polygons = {validatedPolygon({square(0, 0, 10), {hole}}, "frame")};
  }
  std::vector<Polygon> polygons;
};

TEST_F(SegmentQueries, CrossingSegmentIsBlocked) {
  EXPECT_FALSE(segmentIsClear(polygons, {-5, 5}, {15, 5}));
  EXPECT_EQ(segmentClearance(polygons, {-5, 5}, {15, 5}), 0.0);
  EXPECT_FALSE(segmentIsClear(polygons, {-5, 1}, {1, 1}));  // ends inside
}

TEST_F(SegmentQueries, SegmentInsideThePolygonIsBlocked) {
  EXPECT_FALSE(segmentIsClear(polygons, {1, 1}, {2, 2}));
  EXPECT_EQ(segmentClearance(polygons, {1, 1}, {2, 2}), 0.0);
}

TEST_F(SegmentQueries, TouchingTheBoundaryIsBlocked) {
  EXPECT_FALSE(segmentIsClear(polygons, {10, 10}, {20, 20}));  // a corner
  EXPECT_FALSE(segmentIsClear(polygons, {0, -5}, {0, 15}));    // along an edge
}

TEST_F(SegmentQueries, OutsideSegmentsHaveTheirDistance) {
  EXPECT_TRUE(segmentIsClear(polygons, {-5, -3}, {15, -3}));
  EXPECT_NEAR(segmentClearance(polygons, {-5, -3}, {15, -3}), 3.0, 1e-12);
  EXPECT_TRUE(segmentIsClear(polygons, {13, 0}, {13, 10}));
  EXPECT_NEAR(segmentClearance(polygons, {13, 0}, {13, 10}), 3.0, 1e-12);
  EXPECT_NEAR(segmentClearance(polygons, {12, 14}, {12, 14}), std::sqrt(20.0), 1e-12);
  EXPECT_NEAR(segmentClearance(polygons, {13, 14}, {20, 30}), 5.0, 1e-12);  // nearest: corner
}

TEST_F(SegmentQueries, SegmentInsideTheHoleIsClear) {
  EXPECT_TRUE(segmentIsClear(polygons, {4.5, 4.5}, {5.5, 5.5}));
  EXPECT_NEAR(segmentClearance(polygons, {4.5, 4.5}, {5.5, 5.5}), 0.5, 1e-12);
  EXPECT_TRUE(segmentIsClear(polygons, {5, 5}, {5, 5}));
  EXPECT_NEAR(segmentClearance(polygons, {5, 5}, {5, 5}), 1.0, 1e-12);
  // Leaving the hole through the polygon is blocked.
  EXPECT_FALSE(segmentIsClear(polygons, {5, 5}, {5, 20}));
}

TEST(SegmentQueriesEmpty, NoPolygonsMeansClearAndInfiniteClearance) {
  EXPECT_TRUE(segmentIsClear({}, {0, 0}, {1, 1}));
  EXPECT_EQ(segmentClearance({}, {0, 0}, {1, 1}), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace deroa::geometry
