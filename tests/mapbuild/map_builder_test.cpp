// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/map_builder.hpp"

#include <cmath>
#include <regex>
#include <set>

#include <gtest/gtest.h>
#include <ogr_api.h>

#include "deroa/geometry/error.hpp"
#include "deroa/mapbuild/layer_reader.hpp"

#include "test_gdal.hpp"
#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

namespace fs = std::filesystem;
using geometry::GridSpec;

const fs::path kSamples = DEROA_SAMPLES;
const fs::path kShared = DEROA_SHARED_DATA;

// The six bands, plus "elevation" [m] when the region has a DEM (checked apart: not in [0,1]).
std::vector<std::string> expectedBands(const MapBundle& bundle) {
  std::vector<std::string> want = kBundleBands;
  if (bundle.layers.contains(kElevationBand)) want.push_back(kElevationBand);
  return want;
}

void expectValidBundleLayers(const MapBundle& bundle) {
  EXPECT_EQ(bundle.layers.names(), expectedBands(bundle));
  const auto& prior = bundle.layers.at("prior").mat();
  const auto& obstacle = bundle.layers.at("obstacle").mat();
  for (int r = 0; r < prior.rows; ++r) {
    for (int c = 0; c < prior.cols; ++c) {
      const float p = prior(r, c), o = obstacle(r, c);
      ASSERT_TRUE(p >= 0.0f && p <= 1.0f) << "prior " << p << " at (" << r << "," << c << ")";
      ASSERT_TRUE(o == 0.0f || o == 1.0f) << "obstacle " << o << " at (" << r << "," << c << ")";
      if (o == 1.0f) {
        ASSERT_EQ(p, 0.0f) << "obstacle cell (" << r << "," << c << ")";
      }
    }
  }
  for (const auto& band : kBundleBands) {
    const auto& m = bundle.layers.at(band).mat();
    int nan_cells = 0;  // (OpenCV's m != m does not flag NaN; count by hand)
    for (int r = 0; r < m.rows; ++r) {
      for (int c = 0; c < m.cols; ++c) nan_cells += std::isnan(m(r, c)) ? 1 : 0;
    }
    ASSERT_EQ(nan_cells, 0) << "NaN in " << band;
    double lo = 0, hi = 0;
    cv::minMaxLoc(m, &lo, &hi);
    EXPECT_GE(lo, 0.0) << band;
    EXPECT_LE(hi, 1.0) << band;
  }
}

TEST(BuildMap, SampleRegionGivesSixValidBandsAndAFullManifest) {
  const RegionConfig cfg = loadRegionConfig(kSamples / "andorra" / "region.yaml");
  const BuiltMap built = buildMap(cfg);
  const GridSpec& spec = built.bundle.layers.spec();
  EXPECT_EQ(spec.origin, Eigen::Vector2d(371000, 4716000));
  EXPECT_EQ(spec.cell_size, 100.0);
  EXPECT_EQ(spec.rows, 180);
  EXPECT_EQ(spec.cols, 180);
  EXPECT_TRUE(test::sameCrs(spec.crs_wkt, test::epsgWkt(32631)));
  expectValidBundleLayers(built.bundle);
  const auto& obstacle = built.bundle.layers.at("obstacle").mat();
  EXPECT_GT(cv::countNonZero(obstacle), 0) << "the sample's no-fly zones mark no cell";
  EXPECT_FALSE(built.bundle.obstacles.empty());
  EXPECT_FALSE(built.marks.roads.empty());
  double hi = 0;
  cv::minMaxLoc(built.bundle.layers.at("road_buffer").mat(), nullptr, &hi);
  EXPECT_GT(hi, 0.9);  // cells on roads (line normalization: 1 on a straight road)

  const auto& m = built.bundle.manifest;
  ASSERT_TRUE(m.contains("inputs"));
  std::set<std::string> roles;
  const std::regex hex64("^[0-9a-f]{64}$");
  for (const auto& in : m["inputs"]) {
    const std::string role = in.at("role");
    const fs::path path = in.at("path").get<std::string>();
    const std::string sha = in.at("sha256");
    roles.insert(role);
    EXPECT_TRUE(fs::exists(path)) << path;
    EXPECT_TRUE(std::regex_match(sha, hex64)) << role << ": " << sha;
    EXPECT_EQ(sha, sha256File(path)) << role;
  }
  EXPECT_EQ(roles, (std::set<std::string>{"roads", "dem", "landcover", "no_fly"}));
  EXPECT_TRUE(std::regex_match(m.at("config_sha256").get<std::string>(), hex64));
}

TEST(BuildMap, ContinuousCoverSampleAlsoBuilds) {
  const RegionConfig cfg = loadRegionConfig(kSamples / "andorra" / "region-cover.yaml");
  const BuiltMap built = buildMap(cfg);
  expectValidBundleLayers(built.bundle);
  EXPECT_EQ(built.bundle.layers.spec().cell_size, 250.0);
}

// Road and config in a temporary folder: a north-south road 1.7 km east of the region's east
// edge (σ = 1 km): the road lies outside the region but within the 4σ halo.
TEST(BuildMap, RoadJustOutsideTheRegionRaisesTheBufferAtTheNearEdge) {
  test::TempDir dir;
  test::writeFile(dir / "roads.geojson", R"({"type": "FeatureCollection",
    "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32631"}},
    "features": [{"type": "Feature", "properties": {},
      "geometry": {"type": "LineString", "coordinates": [[411700, 4690000], [411700, 4720000]]}}]})");
  test::writeFile(dir / "region.yaml", R"(name: halo
region:
  crs: EPSG:32631
  extent: [400000, 4700000, 410000, 4710000]
  cell_size_m: 500
layers:
  roads: {path: roads.geojson}
road_buffer: {sigma_m: 1000}
weights: {road: 1.0, flatness: 0.0, shelter: 0.0, vegetation: 0.0}
)");
  const BuiltMap built = buildMap(loadRegionConfig(dir / "region.yaml"));
  const auto& rb = built.bundle.layers.at("road_buffer");
  ASSERT_EQ(rb.cols(), 20);
  ASSERT_EQ(rb.rows(), 20);
  // The road burns the cells of x in [411500, 412000): 4 cells = 2σ east of the last column's
  // centre. On a long straight road Eq. 1 × √(2π)σ is exp(−d²/2σ²) (σ in cells = 2).
  for (int r = 0; r < rb.rows(); ++r) {
    EXPECT_NEAR(rb(r, 19), std::exp(-16.0 / 8.0), 1e-3) << "row " << r;
    EXPECT_NEAR(rb(r, 18), std::exp(-25.0 / 8.0), 1e-3) << "row " << r;
    for (int c = 1; c < rb.cols(); ++c) EXPECT_GE(rb(r, c), rb(r, c - 1));
  }
  expectValidBundleLayers(built.bundle);
}

TEST(BuildMap, RoadBeyondTheHaloIsAnInputErrorNamingTheRoads) {
  test::TempDir dir;
  test::writeFile(dir / "roads.geojson", R"({"type": "FeatureCollection",
    "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32631"}},
    "features": [{"type": "Feature", "properties": {},
      "geometry": {"type": "LineString", "coordinates": [[450000, 4690000], [450000, 4720000]]}}]})");
  test::writeFile(dir / "region.yaml", R"(region:
  crs: EPSG:32631
  extent: [400000, 4700000, 410000, 4710000]
  cell_size_m: 500
layers:
  roads: {path: roads.geojson}
road_buffer: {sigma_m: 1000}
weights: {road: 1.0, flatness: 0.0, shelter: 0.0, vegetation: 0.0}
)");
  try {
    buildMap(loadRegionConfig(dir / "region.yaml"));
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "roads.geojson").string()), std::string::npos)
        << e.what();
  }
}

TEST(BuildMap, GridOverTheCellLimitFailsBeforeReadingLayers) {
  test::TempDir dir;
  test::writeFile(dir / "region.yaml", R"(region:
  crs: EPSG:32631
  extent: [300000, 4600000, 400000, 4700000]
  cell_size_m: 1
layers:
  roads: {path: does-not-exist.gpkg}
weights: {road: 1.0, flatness: 0.0, shelter: 0.0, vegetation: 0.0}
)");
  const RegionConfig cfg = loadRegionConfig(dir / "region.yaml");
  try {
    regionGrid(cfg);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find((dir / "region.yaml").string()), std::string::npos) << msg;
    EXPECT_TRUE(msg.find("10000000000") != std::string::npos ||
                msg.find("1e+10") != std::string::npos)
        << msg;
  }
  EXPECT_THROW(buildMap(cfg), InputError);
}

TEST(BuildMap, RegionGridSnapsTheExtentOutwardToWholeCells) {
  test::TempDir dir;
  test::writeFile(dir / "region.yaml", R"(region:
  crs: EPSG:32631
  extent: [400000, 4700000, 410250, 4709900]
  cell_size_m: 500
)");
  const GridSpec spec = regionGrid(loadRegionConfig(dir / "region.yaml"));
  EXPECT_EQ(spec.cols, 21);
  EXPECT_EQ(spec.rows, 20);
  EXPECT_EQ(spec.origin, Eigen::Vector2d(400000, 4709900));
  EXPECT_GE(spec.maxX(), 410250);
  EXPECT_LE(spec.minY(), 4700000);
}

TEST(BuildMap, AnExtentThatIsNotWholeCellsIsEnlargedWithANote) {
  test::TempDir dir;
  fs::copy_file(fs::path(DEROA_TEST_DATA) / "bad" / "build-out-holds-the-config" / "roads.geojson",
                dir / "roads.geojson");
  test::writeFile(dir / "region.yaml", R"(region:
  crs: EPSG:32631
  extent: [380000, 4700000, 381050, 4701030]
  cell_size_m: 100
layers:
  roads: {path: roads.geojson}
road_buffer: {sigma_m: 200}
weights: {road: 1, flatness: 0, shelter: 0, vegetation: 0}
)");
  const BuiltMap built = buildMap(loadRegionConfig(dir / "region.yaml"));
  std::string notes;
  for (const auto& n : built.notes) notes += n + "\n";
  EXPECT_NE(notes.find("50 m further east and 70 m further south"), std::string::npos) << notes;
}

// Road vertices read with OGR directly (independently of the library).
std::vector<Eigen::Vector2d> roadVertices(const fs::path& gpkg) {
  test::registerGdal();
  std::vector<Eigen::Vector2d> out;
  GDALDatasetH ds = GDALOpenEx(gpkg.c_str(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr);
  if (ds == nullptr) return out;
  OGRLayerH layer = GDALDatasetGetLayer(ds, 0);
  OGR_L_ResetReading(layer);
  while (OGRFeatureH f = OGR_L_GetNextFeature(layer)) {
    OGRGeometryH g = OGR_F_GetGeometryRef(f);
    if (g != nullptr) {
      for (int i = 0; i < OGR_G_GetPointCount(g); ++i)
        out.emplace_back(OGR_G_GetX(g, i), OGR_G_GetY(g, i));
    }
    OGR_F_Destroy(f);
  }
  GDALClose(ds);
  return out;
}

TEST(BuildMap, SharedAndorraDataAtOneKilometre) {
  const fs::path andorra = kShared / "andorra";
  for (const char* f : {"roads.gpkg", "dem.tif", "landcover_osm.tif"}) {
    if (!fs::exists(andorra / f)) {
      GTEST_SKIP() << "../shared/data/andorra not found (" << (andorra / f).string()
                   << "); skipping the real-data build";
    }
  }
  test::TempDir dir;
  const std::string a = andorra.string();
  test::writeFile(dir / "region.yaml",
                  "name: andorra-1km\nregion:\n  extent_of: dem\n"
                  "  cell_size_m: 1000\nlayers:\n"
                  "  roads: {path: " +
                      a +
                      "/roads.gpkg, layer: roads}\n"
                      "  dem: {path: " +
                      a +
                      "/dem.tif}\n"
                      "  landcover:\n    path: " +
                      a +
                      "/landcover_osm.tif\n"
                      "    classes:\n"
                      "      0: {vegetation: 0.0, shelter: 0.0}\n"
                      "      1: {vegetation: 1.0, shelter: 1.0}\n"
                      "      2: {vegetation: 0.7, shelter: 0.5}\n"
                      "      3: {vegetation: 0.6, shelter: 0.1}\n"
                      "      4: {vegetation: 0.4, shelter: 0.0}\n"
                      "      5: {vegetation: 0.0, shelter: 0.0}\n"
                      "      6: {vegetation: 0.1, shelter: 0.9}\n"
                      "      7: {vegetation: 0.0, shelter: 0.2}\n"
                      "      8: {vegetation: 0.2, shelter: 0.0}\n");
  const BuiltMap built = buildMap(loadRegionConfig(dir / "region.yaml"));
  const GridSpec& spec = built.bundle.layers.spec();
  EXPECT_EQ(spec.cell_size, 1000.0);
  EXPECT_EQ(spec.cols, 37);  // 36.09 km snapped outward
  EXPECT_EQ(spec.rows, 35);  // 34.11 km
  expectValidBundleLayers(built.bundle);

  // Written and read back as a bundle.
  writeBundle(dir / "andorra.map", built.bundle, {});
  const MapBundle back = readBundle(dir / "andorra.map");
  EXPECT_EQ(back.layers.names(), expectedBands(built.bundle));

  // The road buffer is highest around the centroid of the road vertices (the towns), lowest far
  // from it.
  const auto vertices = roadVertices(andorra / "roads.gpkg");
  ASSERT_FALSE(vertices.empty());
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& v : vertices) centroid += v;
  centroid /= static_cast<double>(vertices.size());
  const auto& rb = back.layers.at("road_buffer");
  double near_sum = 0, far_sum = 0;
  int near_n = 0, far_n = 0;
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      const double d = (geometry::cellCenter(spec, {r, c}) - centroid).norm();
      if (d <= 5000) {
        near_sum += rb(r, c);
        ++near_n;
      } else if (d >= 14000) {
        far_sum += rb(r, c);
        ++far_n;
      }
    }
  }
  ASSERT_GT(near_n, 0);
  ASSERT_GT(far_n, 0);
  EXPECT_GT(near_sum / near_n, 0.5);
  EXPECT_GT(near_sum / near_n, 1.5 * (far_sum / far_n));
}

}  // namespace
}  // namespace deroa::mapbuild
