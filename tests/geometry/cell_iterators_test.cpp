// SPDX-License-Identifier: MIT
#include "deroa/geometry/cell_iterators.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "test_geometry.hpp"
#include "test_support.hpp"

namespace deroa::geometry {
namespace {

using CellSet = std::set<std::pair<int, int>>;

CellSet asSet(const std::vector<Cell>& cells) {
  CellSet s;
  for (Cell c : cells) s.insert({c.row, c.col});
  return s;
}

GridSpec unitGrid() {
  GridSpec spec;
  spec.origin = {0.0, 10.0};
  spec.cell_size = 1.0;
  spec.rows = 10;
  spec.cols = 10;
  return spec;
}

// Closed square of a cell in grid coordinates (u = col, v = row), grown by tol.
std::optional<std::pair<double, double>> clipToCell(const Eigen::Vector2d& p,
                                                    const Eigen::Vector2d& q, Cell c, double tol) {
  return test::clipSegment(p, q, c.col - tol, c.col + 1 + tol, c.row - tol, c.row + 1 + tol);
}

// Consecutive cells differ by one step along one axis, or are diagonal neighbours (share a
// corner); no cell appears twice.
void expectOrderedAndContiguous(const std::vector<Cell>& cells) {
  ASSERT_FALSE(cells.empty());
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const int dr = std::abs(cells[i].row - cells[i - 1].row);
    const int dc = std::abs(cells[i].col - cells[i - 1].col);
    EXPECT_TRUE((dr + dc == 1) || (dr == 1 && dc == 1))
        << "cells " << i - 1 << " (" << cells[i - 1].row << "," << cells[i - 1].col << ") and " << i
        << " (" << cells[i].row << "," << cells[i].col << ") are not neighbours";
  }
  EXPECT_EQ(asSet(cells).size(), cells.size()) << "a cell is listed twice";
}

TEST(CellsOnSegment, DiagonalThroughCornersLightsCrossedAndCornerCells) {
  const GridSpec spec = unitGrid();
  // From the centre of cell (0,0) to the centre of cell (5,5): a 45° line that passes exactly
  // through the grid corners (1,1), (2,2), ... (grid coordinates).
  const auto cells = cellsOnSegment(spec, {0.5, 9.5}, {5.5, 4.5});
  CellSet expected;
  for (int k = 0; k <= 5; ++k) expected.insert({k, k});
  for (int k = 0; k < 5; ++k) {  // supercover: the two cells meeting at each corner passed
    expected.insert({k, k + 1});
    expected.insert({k + 1, k});
  }
  EXPECT_EQ(asSet(cells), expected);
  ASSERT_FALSE(cells.empty());
  EXPECT_EQ(cells.front(), (Cell{0, 0}));
  EXPECT_EQ(cells.back(), (Cell{5, 5}));
  expectOrderedAndContiguous(cells);
}

TEST(CellsOnSegment, AntiDiagonalAndReversedDirection) {
  const GridSpec spec = unitGrid();
  // From the centre of (7,1) north-east to the centre of (3,5), and back.
  for (bool reversed : {false, true}) {
    Eigen::Vector2d a{1.5, 2.5}, b{5.5, 6.5};
    if (reversed) std::swap(a, b);
    const auto cells = cellsOnSegment(spec, a, b);
    CellSet expected;
    for (int k = 0; k <= 4; ++k) expected.insert({7 - k, 1 + k});
    for (int k = 0; k < 4; ++k) {
      expected.insert({7 - k, 2 + k});
      expected.insert({6 - k, 1 + k});
    }
    EXPECT_EQ(asSet(cells), expected) << "reversed " << reversed;
    ASSERT_FALSE(cells.empty());
    EXPECT_EQ(cells.front(), reversed ? (Cell{3, 5}) : (Cell{7, 1}));
    EXPECT_EQ(cells.back(), reversed ? (Cell{7, 1}) : (Cell{3, 5}));
    expectOrderedAndContiguous(cells);
  }
}

TEST(CellsOnSegment, PointAndAxisParallelSegments) {
  const GridSpec spec = unitGrid();
  const auto point = cellsOnSegment(spec, {3.3, 6.6}, {3.3, 6.6});
  ASSERT_EQ(point.size(), 1u);
  EXPECT_EQ(point[0], (Cell{3, 3}));

  const auto horizontal = cellsOnSegment(spec, {0.2, 4.5}, {6.7, 4.5});
  std::vector<Cell> expected_h;
  for (int c = 0; c <= 6; ++c) expected_h.push_back({5, c});
  EXPECT_EQ(horizontal, expected_h);

  const auto vertical = cellsOnSegment(spec, {2.5, 1.2}, {2.5, 8.9});  // south → north
  std::vector<Cell> expected_v;
  for (int r = 8; r >= 1; --r) expected_v.push_back({r, 2});
  EXPECT_EQ(vertical, expected_v);
}

TEST(CellsOnSegment, RandomSegmentsMatchDenseSamplingAndClipping) {
  GridSpec spec;
  spec.origin = {3.7, 101.3};
  spec.cell_size = 2.5;
  spec.rows = 20;
  spec.cols = 20;
  std::mt19937_64 rng(20261214);
  constexpr int kSegments = 250;
  constexpr int kSamples = 8000;
  for (int s = 0; s < kSegments; ++s) {
    // Mostly inside the grid, some reaching outside it (cells outside must be listed too).
    Eigen::Vector2d a{test::uniform(rng, spec.minX() - 6, spec.maxX() + 6),
                      test::uniform(rng, spec.minY() - 6, spec.maxY() + 6)};
    const double len = test::uniform(rng, 0.0, 40.0);
    const double ang = test::uniform(rng, 0.0, 2 * M_PI);
    Eigen::Vector2d b = a + len * Eigen::Vector2d(std::cos(ang), std::sin(ang));
    if (s % 25 == 0) b.x() = a.x();  // some vertical
    if (s % 25 == 1) b.y() = a.y();  // some horizontal
    SCOPED_TRACE(testing::Message()
                 << "segment " << s << ": (" << a.transpose() << ") -> (" << b.transpose() << ")");
    const auto cells = cellsOnSegment(spec, a, b);
    const CellSet got = asSet(cells);

    // Every cell a dense sampling of the segment hits is listed.
    for (int k = 0; k <= kSamples; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / kSamples);
      const Cell c = cellAtNoBounds(spec, p);
      ASSERT_TRUE(got.count({c.row, c.col}))
          << "sample " << k << " in cell (" << c.row << "," << c.col << ") missing";
    }
    // Every listed cell really meets the segment, and cells come in order along it.
    const Eigen::Vector2d p = worldToGrid(spec, a);
    const Eigen::Vector2d q = worldToGrid(spec, b);
    double last_enter = -1.0;
    for (Cell c : cells) {
      const auto clip = clipToCell(p, q, c, 1e-9);
      ASSERT_TRUE(clip.has_value())
          << "cell (" << c.row << "," << c.col << ") does not meet the segment";
      EXPECT_GE(clip->first, last_enter - 1e-9)
          << "cell (" << c.row << "," << c.col << ") out of order";
      last_enter = clip->first;
    }
    EXPECT_EQ(cells.front(), cellAtNoBounds(spec, a));
    EXPECT_EQ(cells.back(), cellAtNoBounds(spec, b));
    expectOrderedAndContiguous(cells);
  }
}

}  // namespace
}  // namespace deroa::geometry
