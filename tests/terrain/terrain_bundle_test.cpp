// SPDX-License-Identifier: MIT
// The terrain model in the map bundle: region.yaml `terrain:`, map build, manifest, round trip,
// bad input.
#include <cmath>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/mapbuild/bundle.hpp"
#include "deroa/mapbuild/config.hpp"
#include "deroa/mapbuild/map_builder.hpp"
#include "deroa/mapbuild/terrain_build.hpp"

#include "test_gdal.hpp"
#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

namespace fs = std::filesystem;

// A 3 km × 3 km DEM in UTM 31N on 30 m pixels: a valley between two ridges.
void writeDem(const fs::path& path, bool with_crs = true, bool all_nodata = false) {
  const int n = 100;
  std::vector<float> v(static_cast<std::size_t>(n * n));
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const double x = (c - 50) / 50.0;
      v[static_cast<std::size_t>(r * n + c)] =
          all_nodata ? -9999.0F
                     : static_cast<float>(1000.0 + 400.0 * x * x + 20.0 * std::sin(r / 6.0));
    }
  }
  test::writeFloatTiff(path, n, n, {400000.0, 30.0, 0.0, 4700000.0, 0.0, -30.0},
                       with_crs ? test::epsgWkt(32631) : "", {v},
                       all_nodata ? std::optional<double>(-9999.0) : std::nullopt);
}

fs::path writeRegion(const fs::path& dir, const std::string& terrain_yaml) {
  const fs::path yaml = dir / "region.yaml";
  test::writeFile(yaml,
                  "region:\n  crs: EPSG:32631\n  extent: [400000, 4697000, 403000, 4700000]\n"
                  "  cell_size_m: 100\n"
                  "layers:\n  dem: {path: dem.tif}\n"
                  "weights: {road: 0, flatness: 1, shelter: 0, vegetation: 0}\n" +
                      terrain_yaml);
  return yaml;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

TEST(TerrainBundle, MapBuildWritesTerrainAndElevationAndTheBundleRoundTrips) {
  const test::TempDir dir;
  writeDem(dir.path() / "dem.tif");
  const RegionConfig cfg =
      loadRegionConfig(writeRegion(dir.path(), "terrain: {resolution_m: 30}\n"));
  const BuiltMap built = buildMap(cfg);
  ASSERT_TRUE(built.bundle.terrain);
  ASSERT_TRUE(built.bundle.layers.contains(kElevationBand));
  const auto& elevation = built.bundle.layers.at(kElevationBand).mat();
  double lo = 0, hi = 0;
  cv::minMaxLoc(elevation, &lo, &hi);
  EXPECT_GT(lo, 950.0);
  EXPECT_LT(hi, 1450.0);

  const fs::path out = dir.path() / "x.map";
  writeBundle(out, built.bundle, {});
  ASSERT_TRUE(fs::exists(out / "terrain.bt"));
  const MapBundle back = readBundle(out);
  ASSERT_TRUE(back.terrain_bt);
  const auto& t = back.manifest["terrain"];
  EXPECT_EQ(t["resolution_m"].get<double>(), 30.0);
  EXPECT_EQ(t["node_count"].get<std::size_t>(), built.bundle.terrain->nodeCount());
  EXPECT_EQ(t["size_bytes"].get<std::uintmax_t>(), fs::file_size(out / "terrain.bt"));
  EXPECT_EQ(t["sha256"].get<std::string>().size(), 64U);
  EXPECT_EQ(t["extent"][0].get<double>(), 400000.0);

  const geometry::TerrainModel model =
      readBundleTerrain(out, back.manifest, back.layers.spec().crs_wkt);
  EXPECT_EQ(model.nodeCount(), built.bundle.terrain->nodeCount());
  std::mt19937_64 rng(11);
  int hidden = 0;
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Vector3d eye(test::uniform(rng, 400000, 403000),
                              test::uniform(rng, 4697000, 4700000), test::uniform(rng, 1000, 1500));
    const Eigen::Vector2d g(test::uniform(rng, 400000, 403000),
                            test::uniform(rng, 4697000, 4700000));
    const Eigen::Vector3d ground(g.x(), g.y(), *model.surfaceHeight(g));
    const bool v = model.isVisible(eye, ground);
    hidden += v ? 0 : 1;
    ASSERT_EQ(v, built.bundle.terrain->isVisible(eye, ground)) << k;
  }
  EXPECT_GT(hidden, 0);
}

// The elevation band is what exporters keep legs above: against every DEM pixel (naive
// reference), the band of the map cell holding the pixel's centre is never lower; cells with no
// DEM data (a void, and the part of the region west of the DEM) hold the region's highest value.
TEST(TerrainBundle, ElevationBandNeverUnderstatesTheGround) {
  const test::TempDir dir;
  const int n = 100;
  std::mt19937_64 rng(4);
  std::vector<float> v(static_cast<std::size_t>(n * n));
  for (auto& z : v) z = static_cast<float>(test::uniform(rng, 800.0, 2600.0));
  for (int r = 40; r < 60; ++r) {
    for (int c = 40; c < 60; ++c) v[static_cast<std::size_t>(r * n + c)] = -9999.0F;  // a void
  }
  test::writeFloatTiff(dir.path() / "dem.tif", n, n, {400000.0, 30.0, 0.0, 4700000.0, 0.0, -30.0},
                       test::epsgWkt(32631), {v}, -9999.0);
  test::writeFile(dir.path() / "region.yaml",
                  "region:\n  crs: EPSG:32631\n  extent: [399000, 4697000, 403000, 4700000]\n"
                  "  cell_size_m: 100\nlayers:\n  dem: {path: dem.tif}\n"
                  "weights: {road: 0, flatness: 1, shelter: 0, vegetation: 0}\nterrain: false\n");
  const BuiltMap built = buildMap(loadRegionConfig(dir.path() / "region.yaml"));
  const geometry::Raster<float>& band = built.bundle.layers.at(kElevationBand);
  const geometry::GridSpec& spec = band.spec();
  double highest = 0.0;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const float z = v[static_cast<std::size_t>(r * n + c)];
      if (z == -9999.0F) continue;
      const auto cell =
          geometry::cellAt(spec, {400000.0 + 30.0 * (c + 0.5), 4700000.0 - 30.0 * (r + 0.5)});
      ASSERT_TRUE(cell);
      ASSERT_GE(band(*cell), z) << "pixel " << r << ", " << c;
      highest = std::max(highest, double(z));
    }
  }
  const auto west = geometry::cellAt(spec, {399500.0, 4698500.0});
  const auto in_void = geometry::cellAt(spec, {400000.0 + 30.0 * 50, 4700000.0 - 30.0 * 50});
  EXPECT_FLOAT_EQ(band(*west), static_cast<float>(highest)) << "outside the DEM";
  EXPECT_FLOAT_EQ(band(*in_void), static_cast<float>(highest)) << "inside the void";
  bool noted = false;
  for (const auto& note : built.notes) noted |= note.find("no DEM data") != std::string::npos;
  EXPECT_TRUE(noted) << "map build says how many cells have no DEM data";
}

TEST(TerrainBundle, TerrainFalseBuildsNoModelButKeepsTheElevationBand) {
  const test::TempDir dir;
  writeDem(dir.path() / "dem.tif");
  const BuiltMap built = buildMap(loadRegionConfig(writeRegion(dir.path(), "terrain: false\n")));
  EXPECT_FALSE(built.bundle.terrain);
  EXPECT_TRUE(built.bundle.layers.contains(kElevationBand));
  EXPECT_FALSE(built.bundle.manifest.contains("terrain"));
}

TEST(TerrainBundle, BuildingsAreExtrudedFromTheirHeightAttribute) {
  const test::TempDir dir;
  writeDem(dir.path() / "dem.tif");
  test::writeFile(
      dir.path() / "buildings.geojson",
      R"({"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "EPSG:32631"}},
  "features": [{"type": "Feature", "properties": {"height": 150},
    "geometry": {"type": "Polygon", "coordinates": [[[401000, 4698000], [401300, 4698000], [401300, 4698300], [401000, 4698300], [401000, 4698000]]]}}]})");
  const BuiltMap built = buildMap(loadRegionConfig(writeRegion(
      dir.path(), "terrain: {resolution_m: 30, buildings: {path: buildings.geojson}}\n")));
  ASSERT_TRUE(built.bundle.terrain);
  const auto roof = built.bundle.terrain->surfaceHeight({401150, 4698150});
  const auto ground = built.bundle.terrain->surfaceHeight({401150, 4698600});
  ASSERT_TRUE(roof && ground);
  EXPECT_GT(*roof - *ground, 100.0);
  EXPECT_EQ(built.bundle.manifest["terrain"]["buildings"].get<int>(), 1);
}

TEST(TerrainBundle, BadInputIsAClearErrorNamingTheFileAndKey) {
  const test::TempDir dir;
  writeDem(dir.path() / "dem.tif");
  // resolution ≤ 0
  std::string m =
      errorOf([&] { loadRegionConfig(writeRegion(dir.path(), "terrain: {resolution_m: 0}\n")); });
  EXPECT_NE(m.find("region.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("terrain.resolution_m"), std::string::npos) << m;
  // unknown key
  m = errorOf([&] { loadRegionConfig(writeRegion(dir.path(), "terrain: {voxel: 3}\n")); });
  EXPECT_NE(m.find("voxel"), std::string::npos) << m;
  // so fine that the tree would exceed the memory budget: refused before building, with the
  // estimate
  m = errorOf([&] {
    buildMap(loadRegionConfig(
        writeRegion(dir.path(), "terrain: {resolution_m: 0.5, max_memory_mb: 64}\n")));
  });
  EXPECT_NE(m.find("region.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("MiB"), std::string::npos) << m;
  EXPECT_NE(m.find("max_memory_mb"), std::string::npos) << m;
  // buildings without heights
  test::writeFile(
      dir.path() / "nohight.geojson",
      R"({"type": "FeatureCollection", "crs": {"type": "name", "properties": {"name": "EPSG:32631"}},
  "features": [{"type": "Feature", "properties": {"height": null, "name": "x"},
    "geometry": {"type": "Polygon", "coordinates": [[[401000, 4698000], [401300, 4698000], [401300, 4698300], [401000, 4698000]]]}}]})");
  m = errorOf([&] {
    buildMap(loadRegionConfig(
        writeRegion(dir.path(), "terrain: {buildings: {path: nohight.geojson}}\n")));
  });
  EXPECT_NE(m.find("nohight.geojson"), std::string::npos) << m;
  EXPECT_NE(m.find("height"), std::string::npos) << m;
  m = errorOf([&] {
    buildMap(loadRegionConfig(writeRegion(
        dir.path(), "terrain: {buildings: {path: nohight.geojson, height_field: levels}}\n")));
  });
  EXPECT_NE(m.find("levels"), std::string::npos) << m;
  // DEM without CRS, DEM with only nodata
  writeDem(dir.path() / "dem.tif", false);
  m = errorOf([&] { buildMap(loadRegionConfig(writeRegion(dir.path(), ""))); });
  EXPECT_NE(m.find("dem.tif"), std::string::npos) << m;
  EXPECT_NE(m.find("CRS"), std::string::npos) << m;
  writeDem(dir.path() / "dem.tif", true, true);
  m = errorOf([&] { buildMap(loadRegionConfig(writeRegion(dir.path(), ""))); });
  EXPECT_NE(m.find("dem.tif"), std::string::npos) << m;
  EXPECT_NE(m.find("no valid value"), std::string::npos) << m;
}

TEST(TerrainBundle, DamagedTerrainFileIsRejectedNamingIt) {
  const test::TempDir dir;
  writeDem(dir.path() / "dem.tif");
  const BuiltMap built = buildMap(loadRegionConfig(writeRegion(dir.path(), "")));
  const fs::path out = dir.path() / "x.map";
  writeBundle(out, built.bundle, {});
  const std::string bt = test::readFile(out / "terrain.bt");
  test::writeFile(out / "terrain.bt", bt + "tail");
  const std::string m = errorOf([&] { readBundle(out); });
  EXPECT_NE(m.find((out / "terrain.bt").string() + ": is " + std::to_string(bt.size() + 4) +
                   " bytes, but " + (out / "manifest.json").string() + " records " +
                   std::to_string(bt.size())),
            std::string::npos)
      << m;
  std::string flipped = bt;
  flipped[bt.size() / 2] ^= 1;
  test::writeFile(out / "terrain.bt", flipped);
  const std::string m1 = errorOf([&] { readBundle(out); });
  EXPECT_NE(m1.find("terrain.bt: does not match the SHA-256 in"), std::string::npos) << m1;
  fs::remove(out / "terrain.bt");
  const std::string m2 = errorOf([&] { readBundle(out); });
  EXPECT_NE(m2.find("terrain.bt"), std::string::npos) << m2;
}

TEST(TerrainBundle, ATerrainGeoreferenceOffTheGridIsRefused) {
  const test::TempDir dir;
  writeDem(dir.path() / "dem.tif");
  const BuiltMap built = buildMap(loadRegionConfig(writeRegion(dir.path(), "")));
  const fs::path out = dir.path() / "x.map";
  writeBundle(out, built.bundle, {});
  nlohmann::json m = nlohmann::json::parse(test::readFile(out / "manifest.json"));
  auto& t = m["terrain"];
  t["origin"][0] = t["origin"][0].get<double>() + 1e6;
  t["extent"][0] = t["extent"][0].get<double>() + 1e6;
  t["extent"][2] = t["extent"][2].get<double>() + 1e6;
  test::writeFile(out / "manifest.json", m.dump());
  const std::string e = errorOf([&] { readBundle(out); });
  EXPECT_NE(e.find((out / "manifest.json").string() +
                   ": its terrain model covers x 1400000 .. "
                   "1403000, y 4697000 .. 4700000, not the grid of layers.tif (x 400000 .. "
                   "403000, y 4697000 .. 4700000)"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace deroa::mapbuild
