// SPDX-License-Identifier: MIT
// A search area end to end: a probability-of-area map imported with a concave search area
// with a hole, planned and exported. No track cell lies outside the area, the metrics count
// only the cells inside, and the QGroundControl fence includes the area and excludes its hole.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_cli.hpp"
#include "test_geometry.hpp"

namespace deroa::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSamples = DEROA_SAMPLES;

// A "C" of 4 km radius around (382000, 4708000) open to the east, with a round hole: concave.
std::vector<Eigen::Vector2d> outerRing() {
  std::vector<Eigen::Vector2d> ring;
  for (int k = 0; k <= 40; ++k) {
    const double a = M_PI / 4 + 1.5 * M_PI * k / 40;  // 45° .. 315°
    ring.emplace_back(382000 + 4000 * std::cos(a), 4708000 + 4000 * std::sin(a));
  }
  for (int k = 40; k >= 0; --k) {
    const double a = M_PI / 4 + 1.5 * M_PI * k / 40;
    ring.emplace_back(382000 + 1800 * std::cos(a), 4708000 + 1800 * std::sin(a));
  }
  return ring;
}
std::vector<Eigen::Vector2d> holeRing() {
  std::vector<Eigen::Vector2d> ring;
  for (int k = 0; k < 16; ++k) {
    const double a = -2 * M_PI * k / 16;
    ring.emplace_back(379100 + 500 * std::cos(a), 4708000 + 500 * std::sin(a));
  }
  return ring;
}

std::string ringText(std::vector<Eigen::Vector2d> ring) {
  ring.push_back(ring.front());
  std::string s = "[";
  for (std::size_t i = 0; i < ring.size(); ++i) {
    s += (i ? ", [" : "[") + std::to_string(ring[i].x()) + ", " + std::to_string(ring[i].y()) + "]";
  }
  return s + "]";
}

TEST(SearchAreaCli, PlansAndExportsInsideAConcaveAreaWithAHole) {
  TempDir dir;
  const fs::path map = dir.path() / "a.map";
  RunResult r = deroa(
      dir, {"map", "build", (kSamples / "andorra/region.yaml").string(), "--out", map.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const fs::path area = dir.path() / "area.geojson";
  writeFile(area,
            "{\"type\": \"FeatureCollection\", \"crs\": {\"type\": \"name\", \"properties\": "
            "{\"name\": \"urn:ogc:def:crs:EPSG::32631\"}}, \"features\": [{\"type\": "
            "\"Feature\", \"properties\": {}, \"geometry\": {\"type\": \"Polygon\", "
            "\"coordinates\": [" +
                ringText(outerRing()) + ", " + ringText(holeRing()) + "]}}]}\n");
  // The built prior imported as probability of area (the same map, any weights).
  const fs::path imported = dir.path() / "poa.map";
  r = deroa(dir, {"map", "import", (map / "layers.tif").string(), "--prior-kind", "mass",
                  "--search-area", area.string(), "--out", imported.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const fs::path mission = dir.path() / "mission.yaml";
  writeFile(mission,
            "seed: 4\nfleet: {count: 3, base_xy: [380500, 4705800], speed_kmh: 54, "
            "altitude_m: 120}\nsensor: {half_angle_deg: 40}\nmission: {duration_min: 25, "
            "separation_m: 150, comm_range_m: 5000}\n");
  const fs::path out = dir.path() / "m";
  r = deroa(dir, {"plan", "--map", imported.string(), "--mission", mission.string(), "--out",
                  out.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);

  const std::vector<std::vector<Eigen::Vector2d>> rings{outerRing(), holeRing()};
  const json plan = json::parse(readFile(out / "mission.json"));
  int points = 0;
  for (const auto& u : plan["uavs"]) {
    for (const auto& p : u["track"]) {
      const Eigen::Vector2d xy(p["x"].get<double>(), p["y"].get<double>());
      EXPECT_TRUE(insideEvenOdd(rings, xy)) << "UAV " << u["id"] << " at " << xy.transpose();
      ++points;
    }
  }
  EXPECT_GT(points, 100);
  // N_t counts the enterable cells inside only: about the area of the C less its hole.
  const json metrics = json::parse(readFile(out / "metrics.json"));
  const double cells = metrics["cells"]["enterable"].get<double>();
  const double area_m2 = 0.75 * M_PI * (4000.0 * 4000.0 - 1800.0 * 1800.0) - M_PI * 500 * 500;
  EXPECT_NEAR(cells, area_m2 / (100.0 * 100.0), 0.05 * area_m2 / 1e4);
  const json sidecar = json::parse(readFile(out / "map.json"));
  ASSERT_EQ(sidecar["search_area"].size(), 1u);
  EXPECT_EQ(sidecar["search_area"][0]["holes"].size(), 1u);
  // The fence: the area as inclusion polygon, its hole excluded, then the no-fly zones.
  const json qgc = json::parse(readFile(out / "uav-1.plan"));
  const json& fence = qgc["geoFence"]["polygons"];
  ASSERT_GE(fence.size(), 2u);
  EXPECT_TRUE(fence[0]["inclusion"].get<bool>());
  EXPECT_EQ(fence[0]["polygon"].size(), outerRing().size());
  EXPECT_FALSE(fence[1]["inclusion"].get<bool>());
  EXPECT_EQ(fence[1]["polygon"].size(), holeRing().size());

  // A pattern datum in the hole is outside the search area: refused, naming the key.
  const fs::path in_hole = dir.path() / "datum.yaml";
  writeFile(in_hole, readFile(mission) + "planner: {pattern: {datum_xy: [379100, 4708000]}}\n");
  r = deroa(dir, {"plan", "--map", imported.string(), "--mission", in_hole.string(), "--out",
                  (dir.path() / "d").string()});
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_NE(r.err.find("planner.pattern.datum_xy"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside the search area"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "d"));
}

}  // namespace
}  // namespace deroa::test
