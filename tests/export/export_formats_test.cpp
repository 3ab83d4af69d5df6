// SPDX-License-Identifier: MIT
// Every format written for the Andorra sample mission is read
// back by an independent reader — GDAL/OGR's C API for GeoJSON, KML and GPX (feature counts,
// vertex counts, coordinates to 1e-7 degrees against the mission's waypoints converted by OSR),
// nlohmann::json for the .plan (field by field), plain text for WPL and CSV.
#include <cmath>
#include <map>

#include <gdal.h>
#include <ogr_api.h>

#include "deroa/export/palette.hpp"
#include "deroa/planner/mission_document.hpp"

#include "export_test_support.hpp"

namespace deroa::test {
namespace {

using nlohmann::json;
constexpr double kDegTol = 1e-7;

class ExportFormats : public ::testing::Test {
 protected:
  void SetUp() override {
    mission_dir = sampleMissionDir();
    ASSERT_FALSE(mission_dir.empty());
    mission = readJsonFile(mission_dir / "mission.json");
    map = readJsonFile(mission_dir / "map.json");
    waypoints = missionWaypoints(mission);
    altitude = mission["scenario"]["altitude_m"].get<double>();
    ASSERT_GE(waypoints.size(), 2u);
    ASSERT_EQ(mission["scenario"]["altitude_reference"], "agl");
    // The reference rule, written out: each waypoint flies h above the highest ground of the
    // legs meeting there, raised to the least envelope whose legs stay within the climb limit
    // (z'_k = max_j z_j - tan(limit) * |s_j - s_k|); home is the ground at the first waypoint.
    const double slope =
        std::tan(mission["scenario"]["max_climb_deg"].get<double>() * M_PI / 180.0);
    for (const auto& u : mission["uavs"]) {
      const auto& w = u["waypoints"];
      ASSERT_TRUE(w[0].contains("ground_m")) << "the Andorra sample has a DEM";
      std::vector<double> a;
      for (std::size_t k = 0; k < w.size(); ++k) {
        double g = w[k]["ground_m"].get<double>();
        if (k + 1 < w.size()) g = std::max(g, w[k]["leg_max_ground_m"].get<double>());
        if (k > 0) g = std::max(g, w[k - 1]["leg_max_ground_m"].get<double>());
        a.push_back(g + altitude);
      }
      std::vector<double> s(w.size(), 0.0);
      for (std::size_t k = 1; k < w.size(); ++k) {
        s[k] = s[k - 1] + std::hypot(w[k]["x"].get<double>() - w[k - 1]["x"].get<double>(),
                                     w[k]["y"].get<double>() - w[k - 1]["y"].get<double>());
      }
      std::vector<double> raised = a;
      for (std::size_t k = 0; k < w.size(); ++k) {
        for (std::size_t j = 0; j < w.size(); ++j) {
          raised[k] = std::max(raised[k], a[j] - slope * std::abs(s[j] - s[k]));
        }
      }
      amsl.push_back(raised);
      home.push_back(w[0]["ground_m"].get<double>());
    }
  }

  /// Runs `deroa export` for one format into a fresh folder and returns that folder.
  fs::path exportTo(const std::string& format, std::vector<std::string> extra = {}) {
    const fs::path out = scratch / format;
    last = runExport(scratch, mission_dir, format, out, extra);
    EXPECT_EQ(last.exit_code, 0) << describe(last);
    return out;
  }

  std::vector<std::array<double, 2>> expectedLonLat(std::size_t uav_index) const {
    return lonLatByOsr(map["crs_wkt"].get<std::string>(), waypoints[uav_index].second);
  }

  /// Checks a LineString-like geometry against UAV `u`'s waypoints in WGS 84 (and, with_z, the
  /// flown altitudes AMSL).
  void expectPath(OGRGeometryH g, std::size_t u, bool with_z) const {
    const auto expected = expectedLonLat(u);
    ASSERT_EQ(OGR_G_GetPointCount(g), static_cast<int>(expected.size())) << "UAV index " << u;
    for (int i = 0; i < OGR_G_GetPointCount(g); ++i) {
      EXPECT_NEAR(OGR_G_GetX(g, i), expected[i][0], kDegTol) << "UAV index " << u << " point " << i;
      EXPECT_NEAR(OGR_G_GetY(g, i), expected[i][1], kDegTol) << "UAV index " << u << " point " << i;
      if (with_z) {
        const std::size_t k = std::min<std::size_t>(i, amsl[u].size() - 1);
        EXPECT_NEAR(OGR_G_GetZ(g, i), amsl[u][k], 1e-3) << "UAV index " << u << " point " << i;
      }
    }
  }

  TempDir scratch;
  fs::path mission_dir;
  json mission;
  json map;
  std::vector<std::pair<int, std::vector<std::array<double, 2>>>> waypoints;
  double altitude = 0.0;
  std::vector<std::vector<double>> amsl;  ///< expected flown altitude per UAV and waypoint
  std::vector<double> home;               ///< expected take-off altitude per UAV [m AMSL]
  RunResult last;
};

TEST_F(ExportFormats, PlanWritesGeoJsonAndOnePlanPerUavByDefault) {
  EXPECT_TRUE(fs::exists(mission_dir / "mission.geojson"));
  EXPECT_TRUE(fs::exists(mission_dir / "map.json"));
  for (const auto& [id, w] : waypoints) {
    EXPECT_TRUE(fs::exists(mission_dir / ("uav-" + std::to_string(id) + ".plan"))) << id;
  }
  EXPECT_FALSE(map["crs_wkt"].get<std::string>().empty());
  EXPECT_TRUE(sameCrs(map["crs_wkt"].get<std::string>(), epsgWkt(32631)));
  EXPECT_FALSE(map["obstacles"].empty()) << "the Andorra sample has no-fly zones";
}

TEST_F(ExportFormats, TheSampleFolderReadsBackAndWritesTheSameBytes) {
  const planner::MissionDocument doc = planner::loadMissionFolder(mission_dir);
  for (const auto& [name, text] : planner::missionFiles(doc)) {
    EXPECT_EQ(text, readFile(mission_dir / name)) << name;
  }
}

TEST_F(ExportFormats, GeoJsonReadBackByOgrMatchesWaypointsInWgs84) {
  const fs::path out = exportTo("geojson");
  Dataset ds(out / "mission.geojson");
  ASSERT_NE(ds.h, nullptr);
  ASSERT_EQ(GDALDatasetGetLayerCount(ds.h), 1);
  OGRLayerH layer = GDALDatasetGetLayer(ds.h, 0);
  const std::size_t obstacles = map["obstacles"].size();
  EXPECT_EQ(OGR_L_GetFeatureCount(layer, TRUE),
            static_cast<GIntBig>(waypoints.size() + obstacles + 1));
  OGR_L_ResetReading(layer);
  std::size_t paths = 0, no_fly = 0, area = 0;
  for (OGRFeatureH fh; (fh = OGR_L_GetNextFeature(layer)) != nullptr;) {
    Feature f(fh);
    OGRGeometryH g = OGR_F_GetGeometryRef(f.h);
    ASSERT_NE(g, nullptr);
    const std::string kind = f.field("kind");
    if (kind == "uav_path") {
      EXPECT_EQ(wkbFlatten(OGR_G_GetGeometryType(g)), wkbLineString);
      EXPECT_EQ(f.field("uav"), std::to_string(waypoints[paths].first));
      EXPECT_EQ(f.field("status"), mission["uavs"][paths]["status"].get<std::string>());
      EXPECT_DOUBLE_EQ(std::stod(f.field("altitude_m")), altitude);
      EXPECT_EQ(f.field("turns"),
                std::to_string(mission["uavs"][paths]["turns_after_simplification"].get<int>()));
      EXPECT_NE(f.field("fleet_discovery_probability_eq9").find('.'), std::string::npos);
      expectPath(g, paths, true);
      ++paths;
    } else if (kind == "no_fly") {
      EXPECT_EQ(wkbFlatten(OGR_G_GetGeometryType(g)), wkbPolygon);
      ++no_fly;
    } else if (kind == "search_area") {
      EXPECT_EQ(wkbFlatten(OGR_G_GetGeometryType(g)), wkbPolygon);
      ++area;
    } else {
      ADD_FAILURE() << "unexpected feature kind '" << kind << "'";
    }
  }
  EXPECT_EQ(paths, waypoints.size());
  EXPECT_EQ(no_fly, obstacles);
  EXPECT_EQ(area, 1u);
}

double ringSignedArea(const json& ring) {
  double a = 0.0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    a += ring[i][0].get<double>() * ring[i + 1][1].get<double>() -
         ring[i + 1][0].get<double>() * ring[i][1].get<double>();
  }
  return 0.5 * a;
}

TEST_F(ExportFormats, GeoJsonFollowsRfc7946RingsClosedExteriorCounterClockwise) {
  const json fc = readJsonFile(exportTo("geojson") / "mission.geojson");
  EXPECT_EQ(fc["type"], "FeatureCollection");
  EXPECT_FALSE(fc.contains("crs")) << "RFC 7946 has no crs member";
  int polygons = 0;
  for (const auto& f : fc["features"]) {
    EXPECT_EQ(f["type"], "Feature");
    if (f["geometry"]["type"] != "Polygon") {
      for (const auto& p : f["geometry"]["coordinates"]) {
        ASSERT_EQ(p.size(), 3u) << "[lon, lat, alt]";
      }
      continue;
    }
    ++polygons;
    const auto& rings = f["geometry"]["coordinates"];
    for (std::size_t r = 0; r < rings.size(); ++r) {
      ASSERT_GE(rings[r].size(), 4u);
      EXPECT_EQ(rings[r].front(), rings[r].back()) << "ring not closed";
      if (r == 0) {
        EXPECT_GT(ringSignedArea(rings[r]), 0.0) << "exterior ring must be counter-clockwise";
      } else {
        EXPECT_LT(ringSignedArea(rings[r]), 0.0) << "holes must be clockwise";
      }
      for (const auto& p : rings[r]) {
        EXPECT_GT(p[0].get<double>(), 1.0);  // Andorra: lon ≈ 1.5°, lat ≈ 42.5°
        EXPECT_LT(p[0].get<double>(), 2.0);
        EXPECT_GT(p[1].get<double>(), 42.0);
        EXPECT_LT(p[1].get<double>(), 43.0);
      }
    }
  }
  EXPECT_EQ(polygons, static_cast<int>(map["obstacles"].size()) + 1);
}

TEST_F(ExportFormats, KmlReadBackByOgrMatchesWaypointsWithExplicitAltitudeMode) {
  const fs::path out = exportTo("kml");
  const std::string text = readFile(out / "mission.kml");
  EXPECT_NE(text.find("<altitudeMode>absolute</altitudeMode>"), std::string::npos)
      << "with a DEM every altitude is known above mean sea level";
  Dataset ds(out / "mission.kml");
  ASSERT_NE(ds.h, nullptr);
  OGRLayerH paths = GDALDatasetGetLayerByName(ds.h, "UAV paths");
  ASSERT_NE(paths, nullptr);
  EXPECT_EQ(OGR_L_GetFeatureCount(paths, TRUE), static_cast<GIntBig>(waypoints.size()));
  OGR_L_ResetReading(paths);
  std::size_t u = 0;
  for (OGRFeatureH fh; (fh = OGR_L_GetNextFeature(paths)) != nullptr; ++u) {
    Feature f(fh);
    EXPECT_EQ(f.field("Name"), "UAV " + std::to_string(waypoints[u].first));
    OGRGeometryH g = OGR_F_GetGeometryRef(f.h);
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(wkbFlatten(OGR_G_GetGeometryType(g)), wkbLineString);
    expectPath(g, u, true);
  }
  EXPECT_EQ(u, waypoints.size());
  OGRLayerH no_fly = GDALDatasetGetLayerByName(ds.h, "No-fly zones");
  ASSERT_NE(no_fly, nullptr);
  EXPECT_EQ(OGR_L_GetFeatureCount(no_fly, TRUE), static_cast<GIntBig>(map["obstacles"].size()));
  OGRLayerH area = GDALDatasetGetLayerByName(ds.h, "Search area");
  ASSERT_NE(area, nullptr);
  EXPECT_EQ(OGR_L_GetFeatureCount(area, TRUE), 1);
}

TEST_F(ExportFormats, KmlColoursMatchPathsPng) {
  const std::string text = readFile(exportTo("kml") / "mission.kml");
  for (const auto& [id, w] : waypoints) {
    const exporter::Rgb c = exporter::uavColour(id);  // as paths.png draws it
    char aabbggrr[9];
    std::snprintf(aabbggrr, sizeof aabbggrr, "ff%02x%02x%02x", c.b, c.g, c.r);
    const std::string style =
        "<Style id=\"uav-" + std::to_string(id) + "\"><LineStyle><color>" + aabbggrr + "</color>";
    EXPECT_NE(text.find(style), std::string::npos) << style;
  }
}

TEST_F(ExportFormats, GpxReadBackByOgrHasOneTrackPerUav) {
  const fs::path out = exportTo("gpx", {"--home-alt-m", "1000"});
  Dataset ds(out / "mission.gpx");
  ASSERT_NE(ds.h, nullptr);
  OGRLayerH tracks = GDALDatasetGetLayerByName(ds.h, "tracks");
  ASSERT_NE(tracks, nullptr);
  EXPECT_EQ(OGR_L_GetFeatureCount(tracks, TRUE), static_cast<GIntBig>(waypoints.size()));
  OGR_L_ResetReading(tracks);
  std::size_t u = 0;
  for (OGRFeatureH fh; (fh = OGR_L_GetNextFeature(tracks)) != nullptr; ++u) {
    Feature f(fh);
    EXPECT_EQ(f.field("name"), "UAV " + std::to_string(waypoints[u].first));
    OGRGeometryH g = OGR_F_GetGeometryRef(f.h);
    ASSERT_NE(g, nullptr);
    ASSERT_EQ(wkbFlatten(OGR_G_GetGeometryType(g)), wkbMultiLineString);
    ASSERT_EQ(OGR_G_GetGeometryCount(g), 1) << "one <trkseg>";
    expectPath(OGR_G_GetGeometryRef(g, 0), u, false);
  }
  EXPECT_EQ(u, waypoints.size());
  OGRLayerH points = GDALDatasetGetLayerByName(ds.h, "track_points");
  ASSERT_NE(points, nullptr);
  OGR_L_ResetReading(points);
  std::size_t n = 0, uav = 0, k = 0;
  for (OGRFeatureH fh; (fh = OGR_L_GetNextFeature(points)) != nullptr; ++n, ++k) {
    Feature f(fh);
    if (k == amsl[uav].size()) {
      ++uav;
      k = 0;
    }
    ASSERT_LT(uav, amsl.size());
    EXPECT_NEAR(std::stod(f.field("ele")), amsl[uav][k], 1e-3)
        << "ele = flown altitude AMSL (DEM), whatever --home-alt-m says";
  }
  std::size_t total = 0;
  for (const auto& [id, w] : waypoints) total += w.size();
  EXPECT_EQ(n, total);
}

TEST_F(ExportFormats, PlanFilesMatchTheQgcStructureFieldByField) {
  const fs::path out = exportTo("plan", {"--home-alt-m", "1023.5"});
  const double cell = map["grid"]["cell_size_m"].get<double>();
  const double speed = mission["scenario"]["speed_mps"].get<double>();
  for (std::size_t u = 0; u < waypoints.size(); ++u) {
    const fs::path file = out / ("uav-" + std::to_string(waypoints[u].first) + ".plan");
    ASSERT_TRUE(fs::exists(file)) << file;
    const json plan = readJsonFile(file);
    EXPECT_EQ(plan["fileType"], "Plan");
    EXPECT_EQ(plan["version"], 1);
    EXPECT_EQ(plan["groundStation"], "deroa");
    const json& m = plan["mission"];
    EXPECT_EQ(m["version"], 2);
    EXPECT_EQ(m["firmwareType"], 12) << "PX4 by default";
    EXPECT_EQ(m["vehicleType"], 1) << "fixed wing by default";
    EXPECT_DOUBLE_EQ(m["cruiseSpeed"].get<double>(), speed);
    EXPECT_DOUBLE_EQ(m["hoverSpeed"].get<double>(), speed);
    EXPECT_EQ(m["globalPlanAltitudeMode"], 1);
    const auto expected = expectedLonLat(u);
    ASSERT_EQ(m["plannedHomePosition"].size(), 3u);
    EXPECT_NEAR(m["plannedHomePosition"][0].get<double>(), expected[0][1], kDegTol);  // lat
    EXPECT_NEAR(m["plannedHomePosition"][1].get<double>(), expected[0][0], kDegTol);  // lon
    EXPECT_DOUBLE_EQ(m["plannedHomePosition"][2].get<double>(), 1023.5);
    const json& items = m["items"];
    ASSERT_EQ(items.size(), expected.size() + 2) << "takeoff + one per waypoint + RTL";
    for (std::size_t i = 0; i < items.size(); ++i) {
      const json& it = items[i];
      EXPECT_EQ(it["type"], "SimpleItem");
      EXPECT_EQ(it["frame"], 3) << "relative to home";
      EXPECT_EQ(it["doJumpId"], static_cast<int>(i) + 1);
      EXPECT_EQ(it["autoContinue"], true);
      ASSERT_EQ(it["params"].size(), 7u);
      for (const auto& p : it["params"]) EXPECT_TRUE(p.is_number() || p.is_null());
    }
    EXPECT_EQ(items.front()["command"], 22);
    EXPECT_DOUBLE_EQ(items.front()["params"][0].get<double>(), 15.0) << "fixed-wing take-off pitch";
    EXPECT_NEAR(items.front()["params"][6].get<double>(), amsl[u][0] - 1023.5, 1e-3);
    EXPECT_EQ(items.back()["command"], 20);
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const json& it = items[k + 1];
      EXPECT_EQ(it["command"], 16);
      const json& p = it["params"];
      EXPECT_DOUBLE_EQ(p[0].get<double>(), 0.0) << "hold";
      EXPECT_DOUBLE_EQ(p[1].get<double>(), cell / 2) << "acceptance radius";
      EXPECT_DOUBLE_EQ(p[2].get<double>(), 0.0) << "pass radius";
      EXPECT_TRUE(p[3].is_null()) << "yaw NaN is written as null";
      EXPECT_NEAR(p[4].get<double>(), expected[k][1], kDegTol);
      EXPECT_NEAR(p[5].get<double>(), expected[k][0], kDegTol);
      EXPECT_NEAR(p[6].get<double>(), amsl[u][k] - 1023.5, 1e-3) << "above the given home";
      EXPECT_TRUE(it["AMSLAltAboveTerrain"].is_null());
      EXPECT_DOUBLE_EQ(it["Altitude"].get<double>(), p[6].get<double>());
      EXPECT_EQ(it["AltitudeMode"], 1);
    }
    const json& fence = plan["geoFence"];
    EXPECT_EQ(fence["version"], 2);
    EXPECT_TRUE(fence["circles"].is_array() && fence["circles"].empty());
    ASSERT_EQ(fence["polygons"].size(), map["obstacles"].size() + 1);
    EXPECT_EQ(fence["polygons"][0]["inclusion"], true) << "search area first";
    for (std::size_t i = 0; i < fence["polygons"].size(); ++i) {
      const json& p = fence["polygons"][i];
      EXPECT_EQ(p["version"], 1);
      if (i > 0) {
        EXPECT_EQ(p["inclusion"], false) << "no-fly";
      }
      ASSERT_GE(p["polygon"].size(), 3u);
      for (const auto& v : p["polygon"]) {
        ASSERT_EQ(v.size(), 2u);
        EXPECT_NEAR(v[0].get<double>(), 42.5, 0.5) << "[lat, lon]";
        EXPECT_NEAR(v[1].get<double>(), 1.5, 0.5) << "[lat, lon]";
      }
    }
    EXPECT_EQ(plan["rallyPoints"]["version"], 2);
    EXPECT_TRUE(plan["rallyPoints"]["points"].is_array() && plan["rallyPoints"]["points"].empty());
  }
}

TEST_F(ExportFormats, PlanFirmwareAndVehicleAreSelectable) {
  const fs::path out = exportTo("plan", {"--firmware", "ardupilot", "--vehicle", "multirotor"});
  const json plan = readJsonFile(out / ("uav-" + std::to_string(waypoints[0].first) + ".plan"));
  EXPECT_EQ(plan["mission"]["firmwareType"], 3);
  EXPECT_EQ(plan["mission"]["vehicleType"], 2);
  EXPECT_DOUBLE_EQ(plan["mission"]["items"][0]["params"][0].get<double>(), 0.0);
}

TEST_F(ExportFormats, WplHasHeaderTwelveTabSeparatedFieldsAndHomeRow) {
  const fs::path out = exportTo("wpl", {"--home-alt-m", "1200"});
  for (std::size_t u = 0; u < waypoints.size(); ++u) {
    const fs::path file = out / ("uav-" + std::to_string(waypoints[u].first) + ".waypoints");
    ASSERT_TRUE(fs::exists(file)) << file;
    const auto lines = splitLines(readFile(file));
    const auto expected = expectedLonLat(u);
    ASSERT_EQ(lines.size(), 1 + 1 + 1 + expected.size() + 1) << "header, home, takeoff, wps, RTL";
    EXPECT_EQ(lines[0], "QGC WPL 110");
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const std::vector<std::string> f = splitFields(lines[i], '\t');
      ASSERT_EQ(f.size(), 12u) << lines[i];
      EXPECT_EQ(lines[i].find(' '), std::string::npos) << "tabs only: " << lines[i];
      EXPECT_EQ(std::stoi(f[0]), static_cast<int>(i) - 1) << "index";
      EXPECT_EQ(f[11], "1") << "autocontinue";
      rows.push_back(f);
    }
    // Row 0: home, current, frame 0 (global, AMSL), NAV_WAYPOINT at the start.
    EXPECT_EQ(rows[0][1], "1");
    EXPECT_EQ(rows[0][2], "0");
    EXPECT_EQ(rows[0][3], "16");
    EXPECT_NEAR(std::stod(rows[0][8]), expected[0][1], kDegTol);
    EXPECT_NEAR(std::stod(rows[0][9]), expected[0][0], kDegTol);
    EXPECT_DOUBLE_EQ(std::stod(rows[0][10]), 1200.0);
    EXPECT_EQ(rows[1][3], "22");
    EXPECT_EQ(rows[1][2], "3");
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const auto& r = rows[k + 2];
      EXPECT_EQ(r[1], "0");
      EXPECT_EQ(r[2], "3");
      EXPECT_EQ(r[3], "16");
      EXPECT_NEAR(std::stod(r[8]), expected[k][1], kDegTol);
      EXPECT_NEAR(std::stod(r[9]), expected[k][0], kDegTol);
      EXPECT_NEAR(std::stod(r[10]), amsl[u][k] - 1200.0, 1e-3);
    }
    EXPECT_EQ(rows.back()[3], "20");
  }
}

TEST_F(ExportFormats, CsvHasOneRowPerWaypoint) {
  const auto lines = splitLines(readFile(exportTo("csv") / "mission.csv"));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "uav,seq,time_s,x,y,lat,lon,alt_amsl_m,alt_above_home_m,ground_m");
  std::size_t row = 1;
  for (std::size_t u = 0; u < waypoints.size(); ++u) {
    const auto expected = expectedLonLat(u);
    const auto& wps = mission["uavs"][u]["waypoints"];
    for (std::size_t k = 0; k < expected.size(); ++k, ++row) {
      ASSERT_LT(row, lines.size());
      const std::vector<std::string> f = splitFields(lines[row]);
      ASSERT_EQ(f.size(), 10u) << lines[row];
      EXPECT_EQ(std::stoi(f[0]), waypoints[u].first);
      EXPECT_EQ(std::stoul(f[1]), k);
      EXPECT_NEAR(std::stod(f[2]), wps[k]["t_s"].get<double>(), 1e-3);
      EXPECT_NEAR(std::stod(f[3]), waypoints[u].second[k][0], 1e-3);
      EXPECT_NEAR(std::stod(f[4]), waypoints[u].second[k][1], 1e-3);
      EXPECT_NEAR(std::stod(f[5]), expected[k][1], kDegTol);
      EXPECT_NEAR(std::stod(f[6]), expected[k][0], kDegTol);
      EXPECT_NEAR(std::stod(f[7]), amsl[u][k], 1e-3);
      EXPECT_NEAR(std::stod(f[8]), amsl[u][k] - home[u], 1e-3) << "home = DEM at the start";
      EXPECT_NEAR(std::stod(f[9]), wps[k]["ground_m"].get<double>(), 1e-3);
    }
  }
  EXPECT_EQ(row, lines.size());
}

/// The highest "highest at most X m" of an export summary.
double highestAboveGround(const std::string& summary) {
  double highest = -1.0;
  for (auto at = summary.find("highest at most "); at != std::string::npos;
       at = summary.find("highest at most ", at + 1)) {
    highest = std::max(highest, std::stod(summary.substr(at + 16)));
  }
  return highest;
}

// Terrain following, end to end on the steep Andorra sample: with it off, the straight legs fly
// far above the valleys; with the default (h / 5) they stay much closer to h.
TEST_F(ExportFormats, TerrainFollowingKeepsTheLegsCloserToThePlannedHeight) {
  const fs::path bundle = mission_dir.parent_path() / "andorra.map";
  const fs::path samples = fs::path(DEROA_SAMPLES) / "andorra";
  const std::string yaml = readFile(samples / "mission.yaml");
  const auto at = yaml.find("  endurance_h:");
  ASSERT_NE(at, std::string::npos);
  // Without the climb limit, which keeps the UAVs higher over the valleys either way.
  auto planAndExport = [&](const std::string& name, const std::string& keys) {
    writeFile(scratch / (name + ".yaml"),
              yaml.substr(0, at) + keys + "  max_climb_deg: 90\n" + yaml.substr(at));
    const RunResult plan =
        deroa(scratch, {"--quiet", "plan", "--map", bundle.string(), "--mission",
                        (scratch / (name + ".yaml")).string(), "--out", (scratch / name).string()});
    EXPECT_EQ(plan.exit_code, 0) << describe(plan);
    const RunResult r = deroa(scratch, {"export", (scratch / name).string(), "--format", "csv",
                                        "--out", (scratch / (name + "-csv")).string()});
    EXPECT_EQ(r.exit_code, 0) << describe(r);
    return r;
  };
  const RunResult off = planAndExport("off", "  terrain_following_m: 0\n");
  const RunResult on = planAndExport("on", "");
  const double with = highestAboveGround(on.out), without = highestAboveGround(off.out);
  EXPECT_GT(without, 3.0 * altitude) << off.out;
  EXPECT_LT(with, 0.5 * without) << on.out;
  EXPECT_GE(with, altitude);
  // Same planned tracks: only waypoints were added.
  EXPECT_EQ(readJsonFile(scratch / "off" / "mission.json")["uavs"][0]["track"],
            mission["uavs"][0]["track"]);
  int added = 0;
  for (const auto& w : mission["uavs"][0]["waypoints"])
    added += w.value("terrain_following", false);
  EXPECT_GT(added, 0);
}

TEST_F(ExportFormats, PlanInAmslFrameUsesGlobalFrameAndDemHome) {
  const fs::path out = exportTo("plan", {"--altitude-frame", "amsl"});
  for (std::size_t u = 0; u < waypoints.size(); ++u) {
    const json m =
        readJsonFile(out / ("uav-" + std::to_string(waypoints[u].first) + ".plan"))["mission"];
    EXPECT_EQ(m["globalPlanAltitudeMode"], 2);
    EXPECT_NEAR(m["plannedHomePosition"][2].get<double>(), home[u], 1e-3) << "DEM at the start";
    const json& items = m["items"];
    for (std::size_t k = 0; k < amsl[u].size(); ++k) {
      const json& it = items[k + 1];
      EXPECT_EQ(it["frame"], 0) << "MAV_FRAME_GLOBAL";
      EXPECT_EQ(it["AltitudeMode"], 2) << "QGC AltitudeModeAbsolute";
      EXPECT_NEAR(it["params"][6].get<double>(), amsl[u][k], 1e-3);
    }
  }
}

TEST_F(ExportFormats, EveryLegStaysAtLeastTheFlightAltitudeAboveTheGroundItCrosses) {
  // leg_max_ground_m itself is checked against dense sampling in the planner's tests; here the
  // exported altitudes (mission.csv's alt_amsl_m) are checked against it.
  const auto lines = splitLines(readFile(exportTo("csv") / "mission.csv"));
  std::size_t row = 1;
  for (std::size_t u = 0; u < amsl.size(); ++u) {
    const auto& w = mission["uavs"][u]["waypoints"];
    std::vector<double> flown;
    for (std::size_t k = 0; k < w.size(); ++k, ++row) {
      ASSERT_LT(row, lines.size());
      const std::vector<std::string> f = splitFields(lines[row]);
      ASSERT_EQ(f.size(), 10u) << lines[row];
      flown.push_back(std::stod(f[7]));
    }
    double highest = 0.0;
    for (std::size_t k = 0; k + 1 < w.size(); ++k) {
      const double leg_max = w[k]["leg_max_ground_m"].get<double>();
      EXPECT_GE(leg_max, w[k]["ground_m"].get<double>());
      EXPECT_GE(leg_max, w[k + 1]["ground_m"].get<double>());
      EXPECT_GE(std::min(flown[k], flown[k + 1]) - leg_max, altitude - 1e-3)
          << "UAV index " << u << " leg " << k + 1;
      highest = std::max(highest,
                         std::max(flown[k], flown[k + 1]) - w[k]["leg_min_ground_m"].get<double>());
    }
    // The summary's "highest at most" is the higher end of each leg over its lowest ground.
    const std::string uav = "UAV " + std::to_string(mission["uavs"][u]["id"].get<int>()) + " (";
    const auto line_at = last.out.find(uav);
    ASSERT_NE(line_at, std::string::npos) << last.out;
    const auto at = last.out.find("highest at most ", line_at);
    ASSERT_NE(at, std::string::npos) << last.out;
    EXPECT_NEAR(std::stod(last.out.substr(at + 16)), highest, 0.06) << last.out;
  }
  EXPECT_NE(last.out.find("height above the ground crossed: lowest"), std::string::npos)
      << last.out;
  EXPECT_NE(last.out.find("m above ground level; each waypoint at that height above the "
                          "highest ground of its legs"),
            std::string::npos)
      << last.out;
}

TEST_F(ExportFormats, SummaryStatesMinimumClearancePerUav) {
  exportTo("csv");
  for (const auto& [id, w] : waypoints) {
    const std::string needle = "UAV " + std::to_string(id) + " (";
    const auto at = last.out.find(needle);
    ASSERT_NE(at, std::string::npos) << last.out;
    const auto line_end = last.out.find('\n', at);
    EXPECT_NE(last.out.substr(at, line_end - at).find("minimum clearance to the nearest obstacle"),
              std::string::npos)
        << last.out;
  }
  EXPECT_NE(last.out.find("wrote "), std::string::npos);
}

}  // namespace
}  // namespace deroa::test
