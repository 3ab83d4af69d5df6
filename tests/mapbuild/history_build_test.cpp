// SPDX-License-Identifier: MIT
// map build with what is known about the target: history layers (GeoJSON sightings, GPX
// tracks) and a last known position, through region.yaml as a user writes it.
#include <cmath>

#include <gtest/gtest.h>

#include "deroa/geometry/crs_transform.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/geometry/iso_time.hpp"
#include "deroa/mapbuild/layer_reader.hpp"
#include "deroa/mapbuild/map_builder.hpp"

#include "test_support.hpp"

namespace deroa::mapbuild {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A 3 km × 3 km region of 100 m cells (EPSG:32631) whose only factors are the history and
// the last known position.
const char* kRegion = R"(name: known
region:
  crs: EPSG:32631
  extent: [380000, 4700000, 383000, 4703000]
  cell_size_m: 100
)";

std::string sightingsGeoJson(const std::vector<std::pair<Eigen::Vector2d, std::string>>& seen) {
  std::string features;
  for (const auto& [xy, time] : seen) {
    features += std::string(features.empty() ? "" : ",") +
                R"({"type":"Feature","properties":{"time":")" + time +
                R"(","confidence":1},"geometry":{"type":"Point","coordinates":[)" +
                std::to_string(xy.x()) + "," + std::to_string(xy.y()) + "]}}";
  }
  return R"({"type":"FeatureCollection","crs":{"type":"name","properties":{"name":"EPSG:32631"}},)"
         R"("features":[)" +
         features + "]}";
}

// A GPX track through `xy` (UTM 31N), one point a minute from `start`.
std::string gpxTrack(const std::vector<Eigen::Vector2d>& xy, double start) {
  const auto lon_lat = geometry::toLonLat(xy, projectedMetricCrsWkt("EPSG:32631", "test"));
  std::string points;
  for (std::size_t k = 0; k < xy.size(); ++k) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "<trkpt lat=\"%.8f\" lon=\"%.8f\"><time>%s</time></trkpt>\n",
                  lon_lat[k].y(), lon_lat[k].x(),
                  geometry::formatIsoTime(start + 60.0 * k).c_str());
    points += buf;
  }
  return "<?xml version=\"1.0\"?>\n<gpx version=\"1.1\" creator=\"test\" "
         "xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><name>walk</name><trkseg>\n" +
         points + "</trkseg></trk></gpx>\n";
}

BuiltMap build(const test::TempDir& dir, const std::string& more) {
  test::writeFile(dir / "region.yaml", std::string(kRegion) + more);
  return buildMap(loadRegionConfig(dir / "region.yaml"));
}

std::string buildError(const test::TempDir& dir, const std::string& more) {
  try {
    build(dir, more);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for\n" << more;
  return "";
}

const double kAsOf = *geometry::parseIsoTime("2026-06-01T00:00:00Z");
constexpr double kDay = 86400.0;
const Eigen::Vector2d kA(380550, 4702450);  // cell (5, 5)
const Eigen::Vector2d kB(382450, 4700550);  // cell (24, 24): 19 cells away, > 9 σ

const char* kSightingsOnly = R"(history:
  as_of: 2026-06-01T00:00:00Z
  layers:
    - {kind: sightings, path: seen.geojson, sigma_m: 200, half_life_days: 30}
weights: {road: 0, flatness: 0, shelter: 0, vegetation: 0, history: 1}
)";

TEST(HistoryBuild, ASightingOneHalfLifeOldWeighsHalf) {
  test::TempDir dir;
  test::writeFile(dir / "seen.geojson",
                  sightingsGeoJson({{kA, "2026-06-01T00:00:00Z"},
                                    {kB, geometry::formatIsoTime(kAsOf - 30 * kDay)}}));
  const BuiltMap built = build(dir, kSightingsOnly);
  const auto& history = built.bundle.layers.at(kHistoryBand);
  EXPECT_NEAR(history(5, 5), 1.0, 1e-6);
  EXPECT_NEAR(history(24, 24), 0.5, 1e-6);
  // The kernel: σ = 2 cells, so one cell away exp(−1/8) of the peak.
  EXPECT_NEAR(history(5, 6), std::exp(-1.0 / 8.0), 1e-5);
  EXPECT_NEAR(built.bundle.layers.at("prior")(24, 24), 0.5, 1e-6);  // history weight 1
  EXPECT_EQ(built.bundle.manifest["parameters"]["combine"], "sum");
  EXPECT_EQ(built.marks.history_points.size(), 2u);
}

TEST(HistoryBuild, AGpxTrackCountsAlongItsLengthWithItsPointTimes) {
  test::TempDir dir;
  // West to east along row 15, then a sighting far away to compare with.
  std::vector<Eigen::Vector2d> walk;
  for (int k = 0; k <= 10; ++k) walk.emplace_back(380550 + 100.0 * k, 4701450);
  test::writeFile(dir / "walks.gpx", gpxTrack(walk, kAsOf - 400 * kDay));
  const BuiltMap built = build(dir, R"(history:
  as_of: 2026-06-01T00:00:00Z
  layers:
    - {kind: tracks, path: walks.gpx, sigma_m: 100, half_life_days: 400}
weights: {road: 0, flatness: 0, shelter: 0, vegetation: 0, history: 1}
)");
  const auto& history = built.bundle.layers.at(kHistoryBand);
  // Away from its ends a straight track is flat along its length and falls off across it.
  EXPECT_NEAR(history(15, 10), 1.0, 2e-3);
  EXPECT_NEAR(history(15, 8), history(15, 12), 1e-5);
  EXPECT_NEAR(history(14, 10), std::exp(-0.5), 2e-3);
  EXPECT_LT(history(15, 25), 1e-6);
  ASSERT_EQ(built.marks.history_tracks.size(), 1u);
  const auto& layer = built.bundle.manifest["parameters"]["history"]["layers"][0];
  EXPECT_EQ(layer["kind"], "tracks");
  EXPECT_EQ(layer["features_used"], 1);
  EXPECT_EQ(layer["oldest"], geometry::formatIsoTime(kAsOf - 400 * kDay + 30));  // segment mid
}

TEST(HistoryBuild, BadHistoryNamesTheFileTheFeatureAndTheKey) {
  test::TempDir dir;
  test::writeFile(dir / "seen.geojson", sightingsGeoJson({{kA, "2026-07-01T00:00:00Z"}}));
  std::string m = buildError(dir, kSightingsOnly);
  EXPECT_NE(m.find("seen.geojson: feature 0"), std::string::npos) << m;
  EXPECT_NE(m.find("after history.as_of"), std::string::npos) << m;

  test::writeFile(dir / "seen.geojson", sightingsGeoJson({{kA, "last tuesday"}}));
  m = buildError(dir, kSightingsOnly);
  EXPECT_NE(m.find("key 'time'"), std::string::npos) << m;
  EXPECT_NE(m.find("ISO 8601"), std::string::npos) << m;

  test::writeFile(dir / "seen.geojson",
                  sightingsGeoJson({{Eigen::Vector2d(390000, 4710000), "2026-01-01T00:00:00Z"}}));
  m = buildError(dir, kSightingsOnly);
  EXPECT_NE(m.find("history.layers[0]"), std::string::npos) << m;
  EXPECT_NE(m.find("within reach of the region"), std::string::npos) << m;

  test::writeFile(dir / "seen.geojson",
                  R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":)"
                  R"({"confidence":1},"geometry":{"type":"Point","coordinates":[1.55,42.45]}}]})");
  m = buildError(dir, kSightingsOnly);
  EXPECT_NE(m.find("key 'time' is missing"), std::string::npos) << m;
  EXPECT_NE(m.find("default_time"), std::string::npos) << m;

  m = buildError(dir, R"(history:
  layers:
    - {kind: tracks, path: seen.geojson, sigma_m: 200}
weights: {road: 0, flatness: 0, shelter: 0, vegetation: 0, history: 1}
)");
  EXPECT_NE(m.find("is a Point"), std::string::npos) << m;
  EXPECT_NE(m.find("LineString"), std::string::npos) << m;

  m = buildError(dir, R"(history:
  layers:
    - {kind: sightings, path: seen.geojson, sigma_m: 200}
)");
  EXPECT_NE(m.find("weights.history is 0"), std::string::npos) << m;
}

TEST(HistoryBuild, AnUndatedFeatureTakesTheDefaultTime) {
  test::TempDir dir;
  test::writeFile(dir / "seen.geojson",
                  R"({"type":"FeatureCollection","features":[{"type":"Feature","properties":)"
                  R"({"confidence":1},"geometry":{"type":"Point","coordinates":[1.55,42.45]}}]})");
  const BuiltMap built = build(dir, R"(history:
  as_of: 2026-06-01T00:00:00Z
  layers:
    - {kind: sightings, path: seen.geojson, sigma_m: 200, half_life_days: 30,
       default_time: 2026-05-02T00:00:00Z}
weights: {road: 0, flatness: 0, shelter: 0, vegetation: 0, history: 1}
)");
  EXPECT_EQ(built.bundle.manifest["parameters"]["history"]["layers"][0]["oldest"],
            "2026-05-02T00:00:00.000Z");
}

TEST(LastKnownBuild, TheRingsCentreOnThePositionAndHoldTheirQuantiles) {
  test::TempDir dir;
  // Rings well inside the 3 km region: 25 / 50 / 75 / 95 % within 0.2 / 0.4 / 0.7 / 1.2 km.
  const BuiltMap built = build(dir, R"(last_known:
  xy: [381550, 4701450]
  time: 2026-05-31T15:40:00Z
  radii_km: [0.2, 0.4, 0.7, 1.2]
weights: {road: 0, flatness: 0, shelter: 0, vegetation: 0, last_known: 1}
)");
  const auto& band = built.bundle.layers.at(kLastKnownBand);
  const json& p = built.bundle.manifest["parameters"]["last_known"];
  EXPECT_NEAR(p["mass_inside_region"].get<double>(), 1.0, 0.02);
  EXPECT_EQ(p["time"], "2026-05-31T15:40:00.000Z");
  ASSERT_EQ(p["rings"].size(), 4u);
  EXPECT_DOUBLE_EQ(p["rings"][2]["radius_m"].get<double>(), 700.0);
  // Symmetric about the LKP cell (15, 15), highest there or next to it, falling off outward.
  EXPECT_NEAR(band(15, 10), band(15, 20), 1e-5);
  EXPECT_NEAR(band(10, 15), band(20, 15), 1e-5);
  EXPECT_NEAR(band(12, 12), band(18, 18), 1e-5);
  double peak = 0.0;
  cv::Point at;
  cv::minMaxLoc(band.mat(), nullptr, &peak, nullptr, &at);
  EXPECT_LE(std::abs(at.x - 15) + std::abs(at.y - 15), 2);
  EXPECT_GT(band(15, 17), band(15, 22));
  EXPECT_GT(band(15, 22), band(15, 29));
  // The mass inside the 50 % ring, counted back from the band (mass / peak), is about 50 %.
  const double scale = p["mass_inside_region"].get<double>() / cv::sum(band.mat())[0];
  double within = 0.0;
  for (int r = 0; r < 30; ++r) {
    for (int c = 0; c < 30; ++c) {
      if (std::hypot(r - 15, c - 15) * 100.0 <= 400.0) within += band(r, c) * scale;
    }
  }
  EXPECT_NEAR(within, 0.5, 0.03);
  ASSERT_TRUE(built.marks.last_known);
  EXPECT_EQ(built.marks.rings.size(), 4u);
  EXPECT_EQ(built.bundle.layers.at("prior")(15, 10), band(15, 10));  // weight 1, the sum
}

TEST(LastKnownBuild, ACategoryComesFromTheBuiltInTableOrTheUsersTable) {
  test::TempDir dir;
  const std::string weights =
      "weights: {road: 0, flatness: 0, shelter: 0, vegetation: 0, last_known: 1}\n";
  BuiltMap built = build(dir,
                         "last_known: {lat_lon: [42.4527, 1.5594], category: hiker, "
                         "terrain: temperate-flat}\n" +
                             weights);
  json p = built.bundle.manifest["parameters"]["last_known"];
  EXPECT_EQ(p["model"]["category"], "hiker");
  EXPECT_NE(p["model"]["source"].get<std::string>().find("Koester"), std::string::npos);
  EXPECT_DOUBLE_EQ(p["rings"][3]["radius_m"].get<double>(), 9900.0);
  EXPECT_LT(p["mass_inside_region"].get<double>(), 0.5);  // 3 km region, 1.8 km median
  EXPECT_NE(built.notes.back().find("lies inside the region"), std::string::npos);

  test::writeFile(dir / "mine.yaml", R"(source: "our team's records"
quantiles: [0.5, 0.9]
categories:
  child:
    temperate-flat: [0.3, 0.8]
)");
  built = build(dir,
                "last_known: {lat_lon: [42.4527, 1.5594], category: child, "
                "terrain: temperate-flat, table: mine.yaml}\n" +
                    weights);
  p = built.bundle.manifest["parameters"]["last_known"];
  EXPECT_EQ(p["model"]["source"], "our team's records");
  EXPECT_DOUBLE_EQ(p["rings"][1]["share"].get<double>(), 0.9);
  EXPECT_GT(p["mass_inside_region"].get<double>(), 0.9);
  const std::string m = buildError(dir,
                                   "last_known: {lat_lon: [42.4527, 1.5594], category: "
                                   "child, terrain: temperate-flat}\n" +
                                       weights);
  EXPECT_NE(m.find("last_known.category"), std::string::npos) << m;
  EXPECT_NE(m.find("hiker"), std::string::npos) << m;
}

TEST(LastKnownBuild, TheProductIsTheRingsTimesWhereRenormalized) {
  test::TempDir dir;
  test::writeFile(dir / "seen.geojson",
                  sightingsGeoJson({{kA, "2026-05-01T00:00:00Z"}, {kB, "2026-05-01T00:00:00Z"}}));
  const std::string known = R"(history:
  layers:
    - {kind: sightings, path: seen.geojson, sigma_m: 300}
last_known: {xy: [381550, 4701450], radii_km: [0.2, 0.4, 0.7, 1.2]}
)";
  const BuiltMap built =
      build(dir, known +
                     "combine: product\nweights: {road: 0, flatness: 0, shelter: 0, "
                     "vegetation: 0, history: 1, last_known: 1}\n");
  const auto& prior = built.bundle.layers.at("prior");
  const auto& rings = built.bundle.layers.at(kLastKnownBand);
  const auto& history = built.bundle.layers.at(kHistoryBand);
  double best = 0.0;
  for (int r = 0; r < 30; ++r) {
    for (int c = 0; c < 30; ++c) best = std::max(best, double(rings(r, c)) * history(r, c));
  }
  for (int r = 0; r < 30; ++r) {
    for (int c = 0; c < 30; ++c) {
      ASSERT_NEAR(prior(r, c), rings(r, c) * history(r, c) / best, 1e-5) << r << "," << c;
    }
  }
  EXPECT_EQ(built.bundle.manifest["parameters"]["combine"], "product");
  std::string m = buildError(dir, known +
                                      "combine: product\nweights: {road: 0, flatness: 0, "
                                      "shelter: 0, vegetation: 0, history: 0, last_known: 1}\n");
  EXPECT_NE(m.find("weights.history is 0"), std::string::npos) << m;
  m = buildError(dir,
                 "combine: product\nweights: {road: 0, flatness: 0, shelter: 0, "
                 "vegetation: 0, history: 1}\n" +
                     known.substr(0, known.find("last_known")));
  EXPECT_NE(m.find("give last_known"), std::string::npos) << m;
}

}  // namespace
}  // namespace deroa::mapbuild
