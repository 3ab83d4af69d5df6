// SPDX-License-Identifier: MIT
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/mapbuild/layer_reader.hpp"
#include "deroa/mapbuild/road_buffer.hpp"

#include "test_gdal.hpp"
#include "test_geometry.hpp"
#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

using geometry::Cell;
using geometry::GridSpec;

GridSpec burnGrid() {
  GridSpec spec;
  spec.origin = {1000.0, 2000.0};
  spec.cell_size = 10.0;
  spec.rows = 30;
  spec.cols = 30;
  return spec;
}

// Cells of the grid that a dense sampling of the polyline hits.
std::set<std::pair<int, int>> sampledCells(const GridSpec& spec, const Polyline& line) {
  std::set<std::pair<int, int>> cells;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    constexpr int kSamples = 20000;
    for (int k = 0; k <= kSamples; ++k) {
      const Eigen::Vector2d p = line[i] + (line[i + 1] - line[i]) * (double(k) / kSamples);
      const auto c = geometry::cellAt(spec, p);
      if (c) cells.insert({c->row, c->col});
    }
  }
  return cells;
}

bool meetsPolyline(const GridSpec& spec, const Polyline& line, int r, int c, double tol) {
  const double s = spec.cell_size;
  const double x0 = spec.origin.x() + c * s, y1 = spec.origin.y() - r * s;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    if (test::clipSegment(line[i], line[i + 1], x0 - tol, x0 + s + tol, y1 - s - tol, y1 + tol)) {
      return true;
    }
  }
  return false;
}

TEST(BurnRoads, DiagonalPolylineLightsEveryCrossedCell) {
  const GridSpec spec = burnGrid();
  // North-west to south-east and on to the east, not through cell corners; it leaves the grid.
  const Polyline line = {{1003.3, 1996.1}, {1187.9, 1801.2}, {1341.7, 1733.3}};
  const auto mask = burnRoads(spec, {line});
  const auto sampled = sampledCells(spec, line);
  ASSERT_GT(sampled.size(), 40u);
  for (const auto& [r, c] : sampled) {
    EXPECT_EQ(mask(r, c), 1) << "crossed cell (" << r << "," << c << ") not lit";
  }
  int lit = 0;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      if (!mask(r, c)) continue;
      ++lit;
      EXPECT_TRUE(meetsPolyline(spec, line, r, c, 1e-6))
          << "cell (" << r << "," << c << ") lit but the road does not meet it";
      EXPECT_EQ(mask(r, c), 1);
    }
  }
  EXPECT_GE(lit, static_cast<int>(sampled.size()));
}

TEST(BurnRoads, RandomPolylinesMatchSampledCells) {
  const GridSpec spec = burnGrid();
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 20; ++trial) {
    Polyline line;
    const int n = test::uniformInt(rng, 2, 6);
    for (int k = 0; k < n; ++k) {
      line.emplace_back(test::uniform(rng, spec.minX() - 30, spec.maxX() + 30),
                        test::uniform(rng, spec.minY() - 30, spec.maxY() + 30));
    }
    const auto mask = burnRoads(spec, {line});
    for (const auto& [r, c] : sampledCells(spec, line)) {
      ASSERT_EQ(mask(r, c), 1) << "trial " << trial << ": cell (" << r << "," << c << ")";
    }
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) {
        if (mask(r, c)) {
          ASSERT_TRUE(meetsPolyline(spec, line, r, c, 1e-6))
              << "trial " << trial << ": cell (" << r << "," << c << ")";
        }
      }
    }
  }
}

TEST(BurnRoads, RoadsOutsideTheGridLightNothing) {
  const GridSpec spec = burnGrid();
  const std::vector<Polyline> roads = {Polyline{{500.0, 500.0}, {900.0, 1900.0}},
                                       Polyline{{2000.0, 0.0}}};
  const auto mask = burnRoads(spec, roads);
  EXPECT_EQ(cv::countNonZero(mask.mat()), 0);
}

// UTM northing on the central meridian: k0 · meridian arc length (WGS 84 series).
double utmNorthingOnCentralMeridian(double lat_deg) {
  const double a = 6378137.0, f = 1 / 298.257223563, k0 = 0.9996;
  const double e2 = f * (2 - f), e4 = e2 * e2, e6 = e4 * e2;
  const double phi = lat_deg * M_PI / 180.0;
  const double m = a * ((1 - e2 / 4 - 3 * e4 / 64 - 5 * e6 / 256) * phi -
                        (3 * e2 / 8 + 3 * e4 / 32 + 45 * e6 / 1024) * std::sin(2 * phi) +
                        (15 * e4 / 256 + 45 * e6 / 1024) * std::sin(4 * phi) -
                        (35 * e6 / 3072) * std::sin(6 * phi));
  return k0 * m;
}

TEST(BurnRoads, ReprojectionPutsAKnownLonLatPointInTheKnownCell) {
  test::TempDir dir;
  const auto path = dir / "road_wgs84.geojson";
  // RFC 7946: WGS 84 longitude, latitude; no "crs" member. A short road going north from
  // lon 3°, lat 0.02° (UTM 31N: on the central meridian, x = 500000).
  test::writeFile(path, R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {"highway": "primary"},
     "geometry": {"type": "LineString", "coordinates": [[3.0, 0.02], [3.0, 0.0201]]}}]})");
  const double y_start = utmNorthingOnCentralMeridian(0.02);
  const double y_end = utmNorthingOnCentralMeridian(0.0201);
  ASSERT_NEAR(y_start, 2210.6, 0.5);  // the value quoted in the issue

  GridSpec spec;
  spec.cell_size = 100.0;
  spec.rows = 9;
  spec.cols = 11;
  // x = 500000 in the middle of column 5; y ≈ 2210.6 .. 2221.7 inside row 4 (2160 .. 2260).
  spec.origin = {500000.0 - 5.5 * spec.cell_size, 2660.0};
  spec.crs_wkt = test::epsgWkt(32631);

  const LinesRead read =
      readLines({path, "", ""}, spec.crs_wkt, {spec.minX(), spec.minY(), spec.maxX(), spec.maxY()});
  EXPECT_EQ(read.features_in_layer, 1);
  EXPECT_EQ(read.features_used, 1);
  ASSERT_EQ(read.lines.size(), 1u);
  ASSERT_EQ(read.lines[0].size(), 2u);
  EXPECT_NEAR(read.lines[0][0].x(), 500000.0, 1e-6);
  EXPECT_NEAR(read.lines[0][0].y(), y_start, 0.01);
  EXPECT_NEAR(read.lines[0][1].x(), 500000.0, 1e-6);
  EXPECT_NEAR(read.lines[0][1].y(), y_end, 0.01);

  const auto mask = burnRoads(spec, read.lines);
  EXPECT_EQ(cv::countNonZero(mask.mat()), 1);
  EXPECT_EQ(mask(4, 5), 1);
}

TEST(BurnRoads, ReadLinesWithAWindowAwayFromTheRoadIsAnInputError) {
  test::TempDir dir;
  const auto path = dir / "road_far.geojson";
  test::writeFile(path, R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {},
     "geometry": {"type": "LineString", "coordinates": [[3.0, 0.02], [3.0, 0.0201]]}}]})");
  const std::string wkt = test::epsgWkt(32631);
  try {
    readLines({path, "", ""}, wkt, {600000, 5000000, 610000, 5010000});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace deroa::mapbuild
