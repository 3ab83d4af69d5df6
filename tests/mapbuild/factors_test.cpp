// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/factors.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

using geometry::Cell;
using geometry::GridSpec;
using geometry::Raster;

GridSpec demGrid(int rows = 20, int cols = 25, double cell = 30.0) {
  GridSpec spec;
  spec.origin = {-300.0, 400.0};
  spec.cell_size = cell;
  spec.rows = rows;
  spec.cols = cols;
  return spec;
}

Raster<float> tiltedPlane(const GridSpec& spec, double a, double b) {
  Raster<float> dem(spec);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const Eigen::Vector2d p = geometry::cellCenter(spec, {r, c});
      dem(r, c) = static_cast<float>(a * p.x() + b * p.y() + 100.0);
    }
  }
  return dem;
}

TEST(Factors, HornSlopeOfATiltedPlane) {
  const std::pair<double, double> planes[] = {
      {0.3, -0.45}, {0.0, 0.0}, {-1.2, 0.0}, {0.0, 0.05}, {2.0, 1.5}};
  for (const auto& [a, b] : planes) {
    const GridSpec spec = demGrid();
    const auto slope = slopeDegrees(tiltedPlane(spec, a, b));
    const double expected = std::atan(std::hypot(a, b)) * 180.0 / M_PI;
    for (int r = 1; r + 1 < spec.rows; ++r) {
      for (int c = 1; c + 1 < spec.cols; ++c) {
        ASSERT_NEAR(slope(r, c), expected, 1e-4)
            << "plane " << a << "," << b << " cell (" << r << "," << c << ")";
      }
    }
  }
}

TEST(Factors, HornSlopeUsesTheCellSize) {
  // The same heights on cells twice as large: half the gradient.
  const GridSpec fine = demGrid(10, 10, 10.0);
  GridSpec coarse = fine;
  coarse.cell_size = 20.0;
  Raster<float> dem_fine = tiltedPlane(fine, 0.2, 0.0);
  Raster<float> dem_coarse(coarse, dem_fine.mat().clone());
  EXPECT_NEAR(slopeDegrees(dem_fine)(5, 5), std::atan(0.2) * 180 / M_PI, 1e-4);
  EXPECT_NEAR(slopeDegrees(dem_coarse)(5, 5), std::atan(0.1) * 180 / M_PI, 1e-4);
}

TEST(Factors, NaNInTheDemMakesItsThreeByThreeNeighbourhoodNaN) {
  const GridSpec spec = demGrid();
  const Cell holes[] = {{7, 9}, {0, 0}, {19, 12}};
  Raster<float> dem = tiltedPlane(spec, 0.1, 0.2);
  for (Cell h : holes) dem(h) = std::numeric_limits<float>::quiet_NaN();
  const auto slope = slopeDegrees(dem);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      bool near_hole = false;
      for (Cell h : holes) near_hole |= std::abs(r - h.row) <= 1 && std::abs(c - h.col) <= 1;
      EXPECT_EQ(std::isnan(slope(r, c)), near_hole) << "cell (" << r << "," << c << ")";
    }
  }
}

TEST(Factors, FlatnessFromSlopeClampsToUnitInterval) {
  GridSpec spec = demGrid(1, 7);
  Raster<float> slope(spec);
  const float values[] = {
      -5.0f, 0.0f, 15.0f, 30.0f, 45.0f, 89.0f, std::numeric_limits<float>::quiet_NaN()};
  for (int c = 0; c < 7; ++c) slope(0, c) = values[c];
  const auto flat = flatnessFromSlope(slope, 30.0);
  const float expected[] = {1.0f, 1.0f, 0.5f, 0.0f, 0.0f, 0.0f};
  for (int c = 0; c < 6; ++c) EXPECT_FLOAT_EQ(flat(0, c), expected[c]) << "slope " << values[c];
  EXPECT_TRUE(std::isnan(flat(0, 6)));
  EXPECT_FLOAT_EQ(flatnessFromSlope(slope, 60.0)(0, 2), 0.75f);
}

TEST(Factors, NormalizedToUnitClamps) {
  GridSpec spec = demGrid(1, 6);
  Raster<float> raw(spec);
  const float values[] = {-1.0f, 0.0f, 2.5f, 5.0f, 7.0f, std::numeric_limits<float>::quiet_NaN()};
  for (int c = 0; c < 6; ++c) raw(0, c) = values[c];
  const auto unit = normalizedToUnit(raw, 0.0, 5.0);
  const float expected[] = {0.0f, 0.0f, 0.5f, 1.0f, 1.0f};
  for (int c = 0; c < 5; ++c) EXPECT_FLOAT_EQ(unit(0, c), expected[c]) << "value " << values[c];
  EXPECT_TRUE(std::isnan(unit(0, 5)));
  const auto shifted = normalizedToUnit(raw, -1.0, 7.0);
  EXPECT_FLOAT_EQ(shifted(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(shifted(0, 1), 0.125f);
  EXPECT_FLOAT_EQ(shifted(0, 4), 1.0f);
}

TEST(Factors, BlockMeanIsNaNAwareAndMatchesANaiveMean) {
  std::mt19937_64 rng(5);
  for (const auto& [rows, cols, k] :
       {std::tuple{30, 40, 5}, std::tuple{32, 41, 5}, std::tuple{9, 9, 3}, std::tuple{7, 11, 1}}) {
    GridSpec fine_spec = demGrid(rows, cols, 10.0);
    GridSpec coarse = fine_spec;
    coarse.cell_size = 10.0 * k;
    coarse.rows = (rows + k - 1) / k;
    coarse.cols = (cols + k - 1) / k;
    Raster<float> fine(fine_spec);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        fine(r, c) = test::uniform01(rng) < 0.3 ? std::numeric_limits<float>::quiet_NaN()
                                                : static_cast<float>(test::uniform(rng, -50, 50));
      }
    }
    // One block entirely NaN.
    for (int r = 0; r < std::min(k, rows); ++r) {
      for (int c = 0; c < std::min(k, cols); ++c) fine(r, c) = std::nanf("");
    }
    const auto mean = blockMean(fine, k, coarse);
    ASSERT_EQ(mean.rows(), coarse.rows);
    ASSERT_EQ(mean.cols(), coarse.cols);
    for (int br = 0; br < coarse.rows; ++br) {
      for (int bc = 0; bc < coarse.cols; ++bc) {
        double sum = 0;
        int n = 0;
        for (int r = br * k; r < (br + 1) * k && r < rows; ++r) {
          for (int c = bc * k; c < (bc + 1) * k && c < cols; ++c) {
            if (!std::isnan(fine(r, c))) {
              sum += fine(r, c);
              ++n;
            }
          }
        }
        if (n == 0) {
          EXPECT_TRUE(std::isnan(mean(br, bc))) << "block " << br << "," << bc;
        } else {
          EXPECT_NEAR(mean(br, bc), sum / n, 1e-4) << "block " << br << "," << bc;
        }
      }
    }
  }
}

TEST(Factors, FillNaNAndFiniteRange) {
  GridSpec spec = demGrid(2, 3);
  Raster<float> r(spec, std::numeric_limits<float>::quiet_NaN());
  auto [lo0, hi0] = finiteRange(r);
  EXPECT_TRUE(std::isnan(lo0) && std::isnan(hi0));
  r(0, 1) = -2.5f;
  r(1, 2) = 7.0f;
  auto [lo, hi] = finiteRange(r);
  EXPECT_EQ(lo, -2.5);
  EXPECT_EQ(hi, 7.0);
  EXPECT_EQ(fillNaN(r, 0.25f), 4);
  EXPECT_EQ(r(0, 0), 0.25f);
  EXPECT_EQ(r(0, 1), -2.5f);
  EXPECT_EQ(fillNaN(r, 0.0f), 0);
}

}  // namespace
}  // namespace deroa::mapbuild
