// SPDX-License-Identifier: MIT
// Bad input through the CLI (STYLE.md §9): each case exits 1 with exactly
// one "deroa: error: " stderr line naming the offending file (and key), and leaves no bundle.
#include <chrono>

#include <gtest/gtest.h>

#include "test_cli.hpp"
#include "test_gdal.hpp"
#include "test_support.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;
const std::string kS = (fs::path(DEROA_SAMPLES) / "andorra").string();

// A valid config referencing the sample layers by absolute path; each test breaks one thing.
struct Config {
  std::string crs = "EPSG:32631";
  std::string extent = "[371000, 4698000, 389000, 4716000]";
  std::string cell = "200";
  std::string roads = "{path: " + kS + "/roads.gpkg, layer: roads}";
  std::string dem = kS + "/dem.tif";
  std::string vegetation = kS + "/vegetation.tif";
  std::string shelter = kS + "/shelter.tif";
  std::string no_fly = kS + "/no_fly.geojson";
  std::string weights = "{road: 0.7, flatness: 0.1, shelter: 0.1, vegetation: 0.1}";
  std::string extra;

  std::string text() const {
    return "name: broken\n"
           "region:\n"
           "  crs: " +
           crs +
           "\n"
           "  extent: " +
           extent +
           "\n"
           "  cell_size_m: " +
           cell +
           "\n"
           "layers:\n"
           "  roads: " +
           roads +
           "\n"
           "  dem: {path: " +
           dem +
           "}\n"
           "  vegetation: {path: " +
           vegetation +
           ", range: [0, 1]}\n"
           "  shelter: {path: " +
           shelter +
           "}\n"
           "  no_fly: {path: " +
           no_fly +
           ", buffer_m: 100}\n"
           "road_buffer: {sigma_m: 500}\n"
           "weights: " +
           weights + "\n" + extra;
  }
};

class BadInput : public ::testing::Test {
 protected:
  fs::path config() const { return dir / "region.yaml"; }
  fs::path out() const { return dir / "out.map"; }
  RunResult build(const Config& cfg) {
    writeFile(config(), cfg.text());
    return deroa(dir, {"map", "build", config().string(), "--out", out().string()});
  }
  // A Float32 GeoTIFF over the sample region (100 m cells).
  void writeRegionRaster(const fs::path& path, float value, const std::string& wkt,
                         std::optional<double> nodata = std::nullopt,
                         std::array<double, 6> gt = {371000, 100, 0, 4716000, 0, -100}) {
    writeFloatTiff(path, 180, 180, gt, wkt, {std::vector<float>(180 * 180, value)}, nodata);
  }
  TempDir dir;
};

TEST_F(BadInput, TheUnbrokenConfigBuilds) {  // the baseline the other cases break
  const RunResult r = build(Config{});
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(fs::exists(out() / "layers.tif"));
}

TEST_F(BadInput, MissingConfigFile) {
  const fs::path missing = dir / "nonexistent.yaml";
  const RunResult r = deroa(dir, {"map", "build", missing.string(), "--out", out().string()});
  expectCleanFailure(r, {missing.string()}, out());
}

TEST_F(BadInput, ConfigNamingAMissingLayerFile) {
  Config cfg;
  cfg.dem = (dir / "missing_dem.tif").string();
  expectCleanFailure(build(cfg), {(dir / "missing_dem.tif").string()}, out());
}

TEST_F(BadInput, CorruptRaster) {
  std::string garbage("II*\0", 4);
  for (int i = 0; i < 4000; ++i) garbage += static_cast<char>((i * 131 + 7) & 0xff);
  writeFile(dir / "dem.tif", garbage);
  Config cfg;
  cfg.dem = (dir / "dem.tif").string();
  expectCleanFailure(build(cfg), {(dir / "dem.tif").string()}, out());
}

TEST_F(BadInput, EmptyVectorLayerAsRoads) {
  writeFile(dir / "empty_roads.geojson", R"({"type": "FeatureCollection", "features": []})");
  Config cfg;
  cfg.roads = "{path: " + (dir / "empty_roads.geojson").string() + "}";
  expectCleanFailure(build(cfg), {(dir / "empty_roads.geojson").string()}, out());
}

TEST_F(BadInput, NodataOnlyRasterAsVegetation) {
  writeRegionRaster(dir / "veg_nodata.tif", -9999.0f, epsgWkt(32631), -9999.0);
  Config cfg;
  cfg.vegetation = (dir / "veg_nodata.tif").string();
  expectCleanFailure(build(cfg), {(dir / "veg_nodata.tif").string()}, out());
}

TEST_F(BadInput, NaNOnlyRasterAsVegetation) {
  writeRegionRaster(dir / "veg_nan.tif", std::nanf(""), epsgWkt(32631));
  Config cfg;
  cfg.vegetation = (dir / "veg_nan.tif").string();
  expectCleanFailure(build(cfg), {(dir / "veg_nan.tif").string()}, out());
}

TEST_F(BadInput, RegionFarFromTheLayers) {
  Config cfg;
  cfg.extent = "[100000, 1000000, 118000, 1018000]";  // ~3300 km south of Andorra
  expectCleanFailure(build(cfg), {kS + "/roads.gpkg"}, out());
}

TEST_F(BadInput, RasterLayerThatDoesNotOverlapTheRegion) {
  // Valid values, but 200 km east of the region.
  writeRegionRaster(dir / "shelter_elsewhere.tif", 0.5f, epsgWkt(32631), std::nullopt,
                    {571000, 100, 0, 4716000, 0, -100});
  Config cfg;
  cfg.shelter = (dir / "shelter_elsewhere.tif").string();
  expectCleanFailure(build(cfg), {(dir / "shelter_elsewhere.tif").string()}, out());
}

TEST_F(BadInput, RasterWithoutCrsAsDem) {
  writeRegionRaster(dir / "dem_nocrs.tif", 1200.0f, "");
  Config cfg;
  cfg.dem = (dir / "dem_nocrs.tif").string();
  expectCleanFailure(build(cfg), {(dir / "dem_nocrs.tif").string(), "CRS"}, out());
}

TEST_F(BadInput, ZeroCellSize) {
  Config cfg;
  cfg.cell = "0";
  expectCleanFailure(build(cfg), {config().string(), "cell_size_m"}, out());
}

TEST_F(BadInput, NegativeCellSize) {
  Config cfg;
  cfg.cell = "-100";
  expectCleanFailure(build(cfg), {config().string(), "cell_size_m"}, out());
}

TEST_F(BadInput, GridOverTwoBillionCellsFailsFastWithTheCellCount) {
  Config cfg;
  cfg.extent = "[300000, 4600000, 400000, 4700000]";  // 100 km × 100 km
  cfg.cell = "1";                                     // 1e10 cells
  const auto start = std::chrono::steady_clock::now();
  const RunResult r = build(cfg);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  expectCleanFailure(r, {config().string()}, out());
  EXPECT_TRUE(r.err.find("10000000000") != std::string::npos ||
              r.err.find("1e+10") != std::string::npos)
      << r.err;
  EXPECT_LT(seconds, 5.0);
}

TEST_F(BadInput, NegativeWeight) {
  Config cfg;
  cfg.weights = "{road: 0.8, flatness: -0.1, shelter: 0.2, vegetation: 0.1}";
  expectCleanFailure(build(cfg), {config().string(), "weights.flatness"}, out());
}

TEST_F(BadInput, WeightsNotSummingToOne) {
  Config cfg;
  cfg.weights = "{road: 0.5, flatness: 0.1, shelter: 0.1, vegetation: 0.1}";
  expectCleanFailure(build(cfg), {config().string(), "weights"}, out());
}

TEST_F(BadInput, UnknownYamlKey) {
  Config cfg;
  cfg.extra = "colour: red\n";
  expectCleanFailure(build(cfg), {config().string(), "colour", ":14:"}, out());
}

TEST_F(BadInput, OutputPathNotWritable) {
  writeFile(dir / "file.txt", "a regular file");
  const fs::path target = dir / "file.txt" / "x.map";
  writeFile(config(), Config{}.text());
  const RunResult r = deroa(dir, {"map", "build", config().string(), "--out", target.string()});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  const auto lines = splitLines(r.err);
  ASSERT_EQ(lines.size(), 1u) << describe(r);
  EXPECT_EQ(lines[0].rfind("deroa: error: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("x.map"), std::string::npos) << lines[0];
  EXPECT_TRUE(fs::is_regular_file(dir / "file.txt"));
  EXPECT_EQ(readFile(dir / "file.txt"), "a regular file");
  EXPECT_TRUE(entriesStartingWith(dir.path(), "file.txt.").empty());
  EXPECT_TRUE(entriesStartingWith(dir.path(), "x.map").empty());
}

TEST_F(BadInput, FailedRebuildKeepsThePreviousBundle) {
  ASSERT_EQ(build(Config{}).exit_code, 0);
  const std::string before = readFile(out() / "layers.tif");
  Config cfg;
  cfg.weights = "{road: 0.5, flatness: 0.1, shelter: 0.1, vegetation: 0.1}";
  const RunResult r = build(cfg);
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_TRUE(readFile(out() / "layers.tif") == before);
  EXPECT_TRUE(tmpSiblings(out()).empty());
}

TEST_F(BadInput, ImportOfARasterWithValuesOutsideUnitInterval) {
  std::vector<float> values(60 * 80);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = 2.0f * i / values.size();
  writeFloatTiff(dir / "prior_0_2.tif", 60, 80, {371000, 100, 0, 4716000, 0, -100}, epsgWkt(32631),
                 {values});
  const RunResult r =
      deroa(dir, {"map", "import", (dir / "prior_0_2.tif").string(), "--out", out().string()});
  expectCleanFailure(r, {(dir / "prior_0_2.tif").string()}, out());
}

TEST_F(BadInput, ImportOfARasterInAGeographicCrs) {
  writeFloatTiff(dir / "prior_lonlat.tif", 60, 80, {1.4, 0.001, 0, 42.7, 0, -0.001}, epsgWkt(4326),
                 {std::vector<float>(60 * 80, 0.5f)});
  const RunResult r =
      deroa(dir, {"map", "import", (dir / "prior_lonlat.tif").string(), "--out", out().string()});
  expectCleanFailure(r, {(dir / "prior_lonlat.tif").string(), "not projected"}, out());
}

TEST_F(BadInput, ImportOfAMissingRaster) {
  const RunResult r =
      deroa(dir, {"map", "import", (dir / "absent.tif").string(), "--out", out().string()});
  expectCleanFailure(r, {(dir / "absent.tif").string()}, out());
}

TEST_F(BadInput, InfoOnAFolderThatIsNoBundle) {
  fs::create_directory(dir / "empty.map");
  const RunResult r = deroa(dir, {"map", "info", (dir / "empty.map").string()});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  const auto lines = splitLines(r.err);
  ASSERT_EQ(lines.size(), 1u) << describe(r);
  EXPECT_NE(lines[0].find((dir / "empty.map").string()), std::string::npos) << lines[0];
}

}  // namespace
}  // namespace deroa::test

namespace deroa::test {
namespace {

TEST_F(BadInput, GridOverTheMemoryBudgetIsRefusedWithTheEstimate) {
  Config cfg;
  cfg.cell = "10";  // 1800 × 1800 cells: about 0.2 GB, over a 0.05 GB budget
  cfg.extra = "limits: {max_memory_gb: 0.05}\n";
  expectCleanFailure(build(cfg), {config().string(), "GB", "limits.max_memory_gb"}, out());
}

}  // namespace
}  // namespace deroa::test
