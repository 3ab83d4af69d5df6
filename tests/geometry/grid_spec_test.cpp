// SPDX-License-Identifier: MIT
#include "deroa/geometry/grid_spec.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace deroa::geometry {
namespace {

GridSpec sampleSpec() {
  GridSpec spec;
  spec.origin = {371234.5, 4716789.25};
  spec.cell_size = 37.5;
  spec.rows = 23;
  spec.cols = 31;
  spec.crs_wkt = "EPSG:32631 (not parsed here)";
  return spec;
}

// A grid whose corners are exactly representable.
GridSpec exactSpec() {
  GridSpec spec;
  spec.origin = {1000.0, 5000.0};
  spec.cell_size = 10.0;
  spec.rows = 7;
  spec.cols = 9;
  return spec;
}

TEST(GridSpec, CellAtCellCenterRoundTripsOverWholeGrid) {
  const GridSpec spec = sampleSpec();
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const Cell cell{r, c};
      const auto back = cellAt(spec, cellCenter(spec, cell));
      ASSERT_TRUE(back.has_value()) << "cell " << r << "," << c;
      EXPECT_EQ(*back, cell) << "cell " << r << "," << c;
      EXPECT_EQ(cellAtNoBounds(spec, cellCenter(spec, cell)), cell);
    }
  }
}

TEST(GridSpec, CellCenterIsHalfACellFromTheCorners) {
  const GridSpec spec = exactSpec();
  const Eigen::Vector2d c00 = cellCenter(spec, {0, 0});
  EXPECT_DOUBLE_EQ(c00.x(), 1005.0);
  EXPECT_DOUBLE_EQ(c00.y(), 4995.0);
  const Eigen::Vector2d c = cellCenter(spec, {2, 3});  // row grows south, col grows east
  EXPECT_DOUBLE_EQ(c.x(), 1035.0);
  EXPECT_DOUBLE_EQ(c.y(), 4975.0);
}

TEST(GridSpec, FourCornerCellsAndCornerPoints) {
  const GridSpec spec = exactSpec();
  const Cell corners[] = {
      {0, 0}, {0, spec.cols - 1}, {spec.rows - 1, 0}, {spec.rows - 1, spec.cols - 1}};
  for (Cell c : corners) {
    const auto back = cellAt(spec, cellCenter(spec, c));
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(*back, c);
  }
  // Cell (r,c) covers x in [x0 + c·s, x0 + (c+1)·s), y in (y0 − (r+1)·s, y0 − r·s].
  const double eps = 1e-7;
  EXPECT_EQ(cellAt(spec, {spec.minX(), spec.maxY()}), std::optional<Cell>(Cell{0, 0}));
  EXPECT_EQ(cellAt(spec, {spec.maxX() - eps, spec.maxY()}),
            std::optional<Cell>(Cell{0, spec.cols - 1}));
  EXPECT_EQ(cellAt(spec, {spec.minX(), spec.minY() + eps}),
            std::optional<Cell>(Cell{spec.rows - 1, 0}));
  EXPECT_EQ(cellAt(spec, {spec.maxX() - eps, spec.minY() + eps}),
            std::optional<Cell>(Cell{spec.rows - 1, spec.cols - 1}));
  // The east and south edges belong to no cell of the grid.
  EXPECT_FALSE(cellAt(spec, {spec.maxX(), spec.maxY()}).has_value());
  EXPECT_FALSE(cellAt(spec, {spec.minX(), spec.minY()}).has_value());
  EXPECT_FALSE(cellAt(spec, {spec.maxX(), spec.minY()}).has_value());
  // Interior cell boundaries: x = x0 + s starts column 1, y = y0 − s starts row 1.
  EXPECT_EQ(cellAt(spec, {spec.minX() + 10.0, spec.maxY() - 10.0}),
            std::optional<Cell>(Cell{1, 1}));
}

TEST(GridSpec, PointsOutsideGiveNullopt) {
  const GridSpec spec = sampleSpec();
  const double s = spec.cell_size;
  const Eigen::Vector2d outside[] = {{spec.minX() - 0.01, spec.maxY() - s},
                                     {spec.maxX() + 0.01, spec.maxY() - s},
                                     {spec.minX() + s, spec.maxY() + 0.01},
                                     {spec.minX() + s, spec.minY() - 0.01},
                                     {spec.minX() - 1e6, spec.maxY() + 1e6},
                                     {spec.maxX() + 5 * s, spec.minY() - 5 * s},
                                     {std::nan(""), spec.maxY() - s},
                                     {spec.minX() + s, std::nan("")},
                                     {std::numeric_limits<double>::infinity(), spec.maxY() - s}};
  for (const auto& p : outside) {
    EXPECT_FALSE(cellAt(spec, p).has_value()) << p.transpose();
  }
  // cellAtNoBounds still gives the (outside) cell index.
  EXPECT_EQ(cellAtNoBounds(spec, {spec.minX() - 0.5 * s, spec.maxY() + 2.5 * s}), (Cell{-3, -1}));
  EXPECT_FALSE(spec.contains(Cell{-3, -1}));
}

TEST(GridSpec, WorldToGridIsContinuousColRow) {
  const GridSpec spec = exactSpec();
  const Eigen::Vector2d g = worldToGrid(spec, {1000.0 + 2.5 * 10.0, 5000.0 - 3.25 * 10.0});
  EXPECT_DOUBLE_EQ(g.x(), 2.5);
  EXPECT_DOUBLE_EQ(g.y(), 3.25);
  const Eigen::Vector2d o = worldToGrid(spec, spec.origin);
  EXPECT_DOUBLE_EQ(o.x(), 0.0);
  EXPECT_DOUBLE_EQ(o.y(), 0.0);
  const Eigen::Vector2d far = worldToGrid(spec, {spec.maxX(), spec.minY()});
  EXPECT_DOUBLE_EQ(far.x(), spec.cols);
  EXPECT_DOUBLE_EQ(far.y(), spec.rows);
}

TEST(GridSpec, GrownByKeepsOldCellCentresAtOffsetCells) {
  const GridSpec spec = sampleSpec();
  for (int margin : {0, 1, 4, 17}) {
    const GridSpec grown = grownBy(spec, margin);
    EXPECT_EQ(grown.rows, spec.rows + 2 * margin);
    EXPECT_EQ(grown.cols, spec.cols + 2 * margin);
    EXPECT_EQ(grown.cell_size, spec.cell_size);
    EXPECT_EQ(grown.crs_wkt, spec.crs_wkt);
    EXPECT_NEAR(grown.minX(), spec.minX() - margin * spec.cell_size, 1e-6);
    EXPECT_NEAR(grown.maxY(), spec.maxY() + margin * spec.cell_size, 1e-6);
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) {
        const Eigen::Vector2d old_centre = cellCenter(spec, {r, c});
        const Eigen::Vector2d new_centre = cellCenter(grown, {r + margin, c + margin});
        ASSERT_NEAR(old_centre.x(), new_centre.x(), 1e-6);
        ASSERT_NEAR(old_centre.y(), new_centre.y(), 1e-6);
        ASSERT_EQ(cellAt(grown, old_centre), std::optional<Cell>(Cell{r + margin, c + margin}));
      }
    }
  }
}

TEST(GridSpec, EqualityComparesEveryField) {
  const GridSpec a = sampleSpec();
  GridSpec b = a;
  EXPECT_EQ(a, b);
  b.rows += 1;
  EXPECT_NE(a, b);
  b = a;
  b.origin.x() += 1.0;
  EXPECT_NE(a, b);
  b = a;
  b.cell_size *= 2;
  EXPECT_NE(a, b);
  b = a;
  b.crs_wkt = "other";
  EXPECT_NE(a, b);
  EXPECT_EQ(a.cellCount(), static_cast<std::int64_t>(a.rows) * a.cols);
}

}  // namespace
}  // namespace deroa::geometry
