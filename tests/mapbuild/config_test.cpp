// SPDX-License-Identifier: MIT
#include "deroa/mapbuild/config.hpp"

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/mapbuild/fusion.hpp"

#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

namespace fs = std::filesystem;

const char* kRegion = R"(name: test
region:
  crs: EPSG:32631
  extent: [371000, 4698000, 389000, 4716000]
  cell_size_m: 100
)";

// Loads `yaml`; expects an InputError whose message contains every string of `parts`.
void expectConfigError(const test::TempDir& dir, const std::string& yaml,
                       const std::vector<std::string>& parts) {
  const fs::path file = dir / "region.yaml";
  test::writeFile(file, yaml);
  try {
    loadRegionConfig(file);
    ADD_FAILURE() << "no InputError for:\n" << yaml;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    for (const auto& p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

TEST(RegionConfig, UnknownTopLevelKeyNamesFileLineAndKey) {
  test::TempDir dir;
  expectConfigError(dir, std::string(kRegion) + "colour: red\n", {":6:", "colour"});
}

// Found by fuzz_region_yaml: a mapping used as a key made yaml-cpp throw past the loader.
TEST(RegionConfig, MappingUsedAsAKeyIsAnInputErrorWithItsPosition) {
  test::TempDir dir;
  expectConfigError(dir,
                    std::string(kRegion) +
                        "layers:\n  landcover:\n    path: lc.tif\n"
                        "    classes:\n      1: {vegetation: 1.0}\n  ?   6: {vegetation: 0.6}\n",
                    {"region.yaml"});
}

TEST(RegionConfig, UnknownNestedKeyNamesFileLineAndKey) {
  test::TempDir dir;
  expectConfigError(dir, std::string(kRegion) + "road_buffer:\n  sigma_m: 500\n  sigmaa_m: 400\n",
                    {":8:", "sigmaa_m"});
  expectConfigError(dir,
                    "region:\n  crs: EPSG:32631\n  extent: [0, 0, 1000, 1000]\n  cellsize: 10\n",
                    {":4:", "cellsize"});
}

TEST(RegionConfig, WrongTypeNamesTheKey) {
  test::TempDir dir;
  expectConfigError(
      dir, "region:\n  crs: EPSG:32631\n  extent: [0, 0, 1000, 1000]\n  cell_size_m: abc\n",
      {"cell_size_m", "abc", ":4:"});
  expectConfigError(dir, std::string(kRegion) + "weights: {road: lots}\n", {"weights.road"});
  expectConfigError(dir, "region:\n  crs: EPSG:32631\n  extent: [0, 0, 1000]\n", {"extent"});
}

TEST(RegionConfig, CellSizeMustBePositive) {
  test::TempDir dir;
  for (const char* bad : {"0", "-100", "-0.5"}) {
    expectConfigError(dir,
                      std::string("region:\n  crs: EPSG:32631\n  extent: [0, 0, 1000, 1000]\n  "
                                  "cell_size_m: ") +
                          bad + "\n",
                      {"cell_size_m"});
  }
}

TEST(RegionConfig, NegativeWeightNamesTheKey) {
  test::TempDir dir;
  expectConfigError(dir,
                    std::string(kRegion) +
                        "weights: {road: 0.8, flatness: -0.1, shelter: 0.2, vegetation: 0.1}\n",
                    {"weights.flatness"});
}

TEST(RegionConfig, SyntaxErrorNamesFileAndLine) {
  test::TempDir dir;
  expectConfigError(dir, std::string(kRegion) + "layers: [unclosed\n", {"YAML"});
}

TEST(RegionConfig, MissingFileIsAnInputErrorNamingIt) {
  test::TempDir dir;
  const fs::path file = dir / "nowhere.yaml";
  try {
    loadRegionConfig(file);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(RegionConfig, DefaultsAreDocumentedValues) {
  test::TempDir dir;
  const fs::path file = dir / "region.yaml";
  test::writeFile(file, "region:\n  crs: EPSG:32631\n  extent: [0, 0, 5000, 4000]\n");
  const RegionConfig cfg = loadRegionConfig(file);
  EXPECT_EQ(cfg.file, file);
  EXPECT_EQ(cfg.crs, "EPSG:32631");
  ASSERT_TRUE(cfg.extent.has_value());
  EXPECT_EQ((*cfg.extent)[2], 5000.0);
  EXPECT_EQ(cfg.cell_size_m, 1000.0);
  EXPECT_EQ(cfg.sigma_m, 2500.0);  // radius 5 km (the paper) → σ = 2.5 km
  EXPECT_FALSE(cfg.radius_m.has_value());
  EXPECT_EQ(cfg.halo_sigmas, 4.0);
  EXPECT_EQ(cfg.normalize, "line");
  EXPECT_EQ(cfg.max_slope_deg, 30.0);
  EXPECT_EQ(cfg.weights.road, 0.7);
  EXPECT_EQ(cfg.weights.flatness, 0.1);
  EXPECT_EQ(cfg.weights.shelter, 0.1);
  EXPECT_EQ(cfg.weights.vegetation, 0.1);
  EXPECT_EQ(cfg.max_cells, 2'000'000'000);
  EXPECT_FALSE(cfg.roads || cfg.dem || cfg.slope || cfg.vegetation || cfg.shelter ||
               cfg.landcover || cfg.no_fly);
}

TEST(RegionConfig, RadiusGivesSigmaHalfTheRadius) {
  test::TempDir dir;
  const fs::path file = dir / "region.yaml";
  test::writeFile(file, std::string(kRegion) + "road_buffer: {radius_m: 3000}\n");
  const RegionConfig cfg = loadRegionConfig(file);
  EXPECT_EQ(cfg.sigma_m, 1500.0);
  ASSERT_TRUE(cfg.radius_m.has_value());
  EXPECT_EQ(*cfg.radius_m, 3000.0);
  expectConfigError(dir, std::string(kRegion) + "road_buffer: {radius_m: 3000, sigma_m: 100}\n",
                    {"radius_m"});
}

TEST(RegionConfig, LayerPathsResolveAgainstTheYamlFolder) {
  test::TempDir dir;
  fs::create_directories(dir / "sub");
  const fs::path file = dir / "sub" / "region.yaml";
  test::writeFile(file, std::string(kRegion) +
                            "layers:\n  roads: {path: data/roads.gpkg, layer: roads}\n"
                            "  dem: {path: /abs/dem.tif}\n"
                            "  no_fly: {path: nf.geojson, buffer_m: 150}\n");
  const RegionConfig cfg = loadRegionConfig(file);
  ASSERT_TRUE(cfg.roads && cfg.dem && cfg.no_fly);
  EXPECT_EQ(cfg.roads->path, dir / "sub" / "data/roads.gpkg");
  EXPECT_EQ(cfg.roads->layer, "roads");
  EXPECT_EQ(cfg.dem->path, fs::path("/abs/dem.tif"));
  EXPECT_EQ(cfg.no_fly->buffer_m, 150.0);
  EXPECT_EQ(cfg.name, "test");
}

TEST(RegionConfig, TheSampleConfigLoads) {
  const RegionConfig cfg = loadRegionConfig(fs::path(DEROA_SAMPLES) / "andorra" / "region.yaml");
  EXPECT_EQ(cfg.cell_size_m, 100.0);
  EXPECT_EQ(cfg.sigma_m, 500.0);
  ASSERT_TRUE(cfg.landcover.has_value());
  EXPECT_EQ(cfg.landcover->classes.size(), 9u);
  EXPECT_DOUBLE_EQ(cfg.landcover->classes.at(1).vegetation, 1.0);
}

TEST(RegionConfig, ADirectoryIsRefusedNamingIt) {
  test::TempDir dir;
  fs::create_directories(dir / "region.yaml");
  try {
    loadRegionConfig(dir / "region.yaml");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "region.yaml").string() + ": is a directory, expected a YAML file");
  }
}

TEST(RegionConfig, AKeyGivenTwiceNamesTheSecondAndTheFirstLine) {
  test::TempDir dir;
  // Top level: two region blocks.
  expectConfigError(dir, std::string(kRegion) + "region:\n  crs: EPSG:32631\n",
                    {":6:1:", "key 'region' is given twice (first at line 2)"});
  // Nested, block style.
  expectConfigError(dir, std::string(kRegion) + "road_buffer:\n  sigma_m: 500\n  sigma_m: 900\n",
                    {":8:3:", "key 'road_buffer.sigma_m' is given twice (first at line 7)"});
  // Nested, flow style, two levels down.
  expectConfigError(
      dir, std::string(kRegion) + "layers:\n  no_fly: {path: a.geojson, path: b.geojson}\n",
      {":7:", "key 'layers.no_fly.path' is given twice (first at line 7)"});
  // A land-cover class code written twice, also as "1" and "01".
  expectConfigError(dir,
                    std::string(kRegion) +
                        "layers:\n  landcover:\n    path: lc.tif\n    classes:\n"
                        "      1: {vegetation: 1.0}\n      01: {vegetation: 0.5}\n",
                    {":11:", "key 'layers.landcover.classes.1' is given twice"});
}

TEST(RegionConfig, DroppedFactorsWithoutAWeightGetNone) {
  test::TempDir dir;
  const fs::path file = dir / "region.yaml";
  test::writeFile(file, std::string(kRegion) +
                            "drop_factors: [shelter, vegetation]\n"
                            "weights: {road: 0.8, flatness: 0.2}\n");
  const RegionConfig cfg = loadRegionConfig(file);
  EXPECT_EQ(cfg.weights.road, 0.8);
  EXPECT_EQ(cfg.weights.flatness, 0.2);
  EXPECT_EQ(cfg.weights.shelter, 0.0);
  EXPECT_EQ(cfg.weights.vegetation, 0.0);
  EXPECT_NO_THROW(validateWeights(cfg.weights, file.string()));
}

TEST(RegionConfig, AWeightWrittenForADroppedFactorStillCounts) {
  test::TempDir dir;
  const fs::path file = dir / "region.yaml";
  test::writeFile(file, std::string(kRegion) +
                            "drop_factors: [shelter]\n"
                            "weights: {road: 0.8, flatness: 0.1, shelter: 0.1}\n");
  const RegionConfig cfg = loadRegionConfig(file);
  EXPECT_EQ(cfg.weights.shelter, 0.1);     // written: kept (and renormalized away at build)
  EXPECT_EQ(cfg.weights.vegetation, 0.1);  // not dropped: its default stays
  EXPECT_THROW(validateWeights(cfg.weights, file.string()), InputError);  // 1.1
}

TEST(RegionConfig, WithoutWeightsTheDefaultsStayForDroppedFactors) {
  test::TempDir dir;
  const fs::path file = dir / "region.yaml";
  test::writeFile(file, std::string(kRegion) + "drop_factors: [shelter, vegetation]\n");
  const RegionConfig cfg = loadRegionConfig(file);
  EXPECT_EQ(cfg.weights.shelter, FusionWeights{}.shelter);
  EXPECT_EQ(cfg.weights.vegetation, FusionWeights{}.vegetation);
  EXPECT_NO_THROW(validateWeights(cfg.weights, file.string()));
}

TEST(RegionConfig, HistoryAndLastKnownAreRead) {
  test::TempDir dir;
  const fs::path file = dir / "region.yaml";
  test::writeFile(file, std::string(kRegion) + R"(history:
  as_of: 2026-06-01T00:00:00Z
  layers:
    - {kind: tracks, path: walks.gpx, sigma_m: 300, half_life_days: 365}
    - kind: sightings
      path: /data/seen.geojson
      radius_m: 400
      weight: 2
      weight_field: confidence
      half_life_days: 30
      default_time: 2025-01-01T00:00:00+01:00
last_known:
  lat_lon: [42.5, 1.52]
  time: 2026-05-31T16:30:00Z
  category: hiker
  terrain: temperate-mountainous
weights: {road: 0.3, flatness: 0.1, shelter: 0.05, vegetation: 0.05, history: 0.2, last_known: 0.3}
combine: product
)");
  const RegionConfig cfg = loadRegionConfig(file);
  ASSERT_EQ(cfg.history.layers.size(), 2u);
  EXPECT_DOUBLE_EQ(*cfg.history.as_of_s, 1780272000.0);
  const HistoryLayer& tracks = cfg.history.layers[0];
  EXPECT_EQ(tracks.kind, HistoryLayer::Kind::Tracks);
  EXPECT_EQ(tracks.vector.path, dir.path() / "walks.gpx");
  EXPECT_DOUBLE_EQ(tracks.sigma_m, 300.0);
  EXPECT_DOUBLE_EQ(*tracks.half_life_s, 365.0 * 86400.0);
  EXPECT_EQ(tracks.vector.yaml_key, "history.layers[0]");
  const HistoryLayer& seen = cfg.history.layers[1];
  EXPECT_EQ(seen.kind, HistoryLayer::Kind::Sightings);
  EXPECT_EQ(seen.vector.path, fs::path("/data/seen.geojson"));
  EXPECT_DOUBLE_EQ(seen.sigma_m, 200.0);  // radius / 2
  EXPECT_DOUBLE_EQ(seen.weight, 2.0);
  EXPECT_EQ(seen.weight_field, "confidence");
  EXPECT_DOUBLE_EQ(*seen.default_time_s, 1735686000.0);  // 2024-12-31T23:00:00Z
  ASSERT_TRUE(cfg.last_known);
  EXPECT_DOUBLE_EQ((*cfg.last_known->lat_lon)[0], 42.5);
  EXPECT_EQ(cfg.last_known->category, "hiker");
  EXPECT_EQ(cfg.last_known->terrain, "temperate-mountainous");
  EXPECT_DOUBLE_EQ(cfg.weights.last_known, 0.3);
  EXPECT_EQ(cfg.combine, Combine::Product);
}

TEST(RegionConfig, BadHistoryAndLastKnownNameTheKey) {
  test::TempDir dir;
  const std::string base(kRegion);
  const std::string layer = "history:\n  layers:\n    - {kind: sightings, path: s.geojson, ";
  expectConfigError(dir, base + layer + "sigma_m: 100, half_life_days: 10}\n",
                    {"history.layers[0].half_life_days", "history.as_of"});
  expectConfigError(dir, base + "history:\n  as_of: yesterday\n  layers: []\n",
                    {"history.as_of", "ISO 8601"});
  expectConfigError(dir, base + layer + "}\n", {"history.layers[0]", "sigma_m"});
  expectConfigError(dir, base + "history:\n  layers:\n    - {kind: lines, path: a, sigma_m: 1}\n",
                    {"history.layers[0].kind", "tracks", "sightings"});
  expectConfigError(dir, base + layer + "sigma_m: 100, default_time: 2025-01-01T00:00:00Z}\n",
                    {"history.layers[0].default_time", "half_life_days"});
  expectConfigError(dir, base + layer + "sigma_m: -3}\n", {"history.layers[0].sigma_m"});
  expectConfigError(dir, base + "last_known: {xy: [380000, 4705000]}\n",
                    {"last_known", "category", "radii_km"});
  expectConfigError(dir, base + "last_known: {xy: [1, 2], lat_lon: [42, 1], category: hiker}\n",
                    {"last_known", "exactly one"});
  expectConfigError(dir, base + "last_known: {lat_lon: [142, 1], category: hiker}\n",
                    {"last_known.lat_lon", "90"});
  expectConfigError(dir, base + "last_known: {xy: [1, 2], category: hiker}\n",
                    {"last_known", "terrain"});
  expectConfigError(dir, base + "last_known: {xy: [1, 2], radii_km: [1, 2, 3]}\n",
                    {"last_known.radii_km", "3 radii for 4 quantiles"});
  expectConfigError(dir,
                    base +
                        "last_known: {xy: [1, 2], category: c, terrain: t, "
                        "radii_km: [1, 2]}\n",
                    {"last_known", "not both"});
  expectConfigError(dir, base + "combine: mean\n", {"combine", "sum", "product"});
  expectConfigError(dir, base + "drop_factors: [hist]\n", {"drop_factors[0]", "last_known"});
}

}  // namespace
}  // namespace deroa::mapbuild
