// SPDX-License-Identifier: MIT
// Mixed fleets that come home: a mission planned through the CLI with two fixed wings and three
// multirotors (fleet.groups) flying sorties (fleet.return_to_base) exports one autopilot file per
// sortie, each taking off from and landing at the UAV's home cell with the items of its vehicle
// type; the fleet-wide formats carry the groups and sorties. A mission that states none of it
// keeps its files per UAV, ending in RTL, with --vehicle's type.
#include <cmath>
#include <map>
#include <set>

#include <gdal.h>
#include <ogr_api.h>

#include "export_test_support.hpp"

namespace deroa::test {
namespace {

using nlohmann::json;
constexpr double kDegTol = 1e-7;

// MAVLink numbers, written out (common.xml).
constexpr int kNavWaypoint = 16, kNavReturnToLaunch = 20, kNavLand = 21, kNavTakeoff = 22;
constexpr int kDoLandStart = 189;
constexpr int kFrameRelativeAlt = 3;

/// The names of the files in `dir` ending in `extension`.
std::set<std::string> fileNames(const fs::path& dir, const std::string& extension) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == extension) names.insert(e.path().filename().string());
  }
  return names;
}

/// One UAV of mission.json with what its autopilot files must show.
struct ExpectedUav {
  int id = 0;
  std::string vehicle;  ///< its group's, "fixed-wing" or "multirotor"
  double speed_mps = 0.0;
  std::array<double, 2> home_lon_lat{};  ///< its take-off cell centre, by OSR
  std::vector<std::size_t> sortie_waypoints;
  std::vector<bool> landed;
};

class ExportSorties : public ::testing::Test {
 protected:
  void SetUp() override {
    mission_dir = mixedFleetMissionDir();
    ASSERT_FALSE(mission_dir.empty());
    const json mission = readJsonFile(mission_dir / "mission.json");
    const json map = readJsonFile(mission_dir / "map.json");
    const json& grid = mission["grid"];
    const double cell = grid["cell_size_m"].get<double>();
    const json& groups = mission["scenario"]["groups"];
    ASSERT_EQ(groups.size(), 2u);
    for (const auto& u : mission["uavs"]) {
      ExpectedUav e;
      e.id = u["id"].get<int>();
      const json& g = groups[u.value("group", 0)];
      e.vehicle = g["vehicle"].get<std::string>();
      e.speed_mps = g["speed_mps"].get<double>();
      // The centre of the take-off cell from its row and column, not from the exporter's path.
      const json& start = u["track"][0];
      const double x = grid["origin_xy"][0].get<double>() + (start["col"].get<int>() + 0.5) * cell;
      const double y = grid["origin_xy"][1].get<double>() - (start["row"].get<int>() + 0.5) * cell;
      e.home_lon_lat = lonLatByOsr(map["crs_wkt"].get<std::string>(), {{x, y}})[0];
      for (const auto& s : u["sorties"]) {
        e.sortie_waypoints.push_back(s["waypoints"].size());
        e.landed.push_back(s.value("landed", false));
      }
      uavs.push_back(e);
    }
  }

  /// Runs `deroa export` into a fresh folder and returns that folder.
  fs::path exportTo(const std::string& format, std::vector<std::string> extra = {}) {
    const fs::path out = scratch / (format + std::to_string(exports++));
    last = runExport(scratch, mission_dir, format, out, extra);
    EXPECT_EQ(last.exit_code, 0) << describe(last);
    return out;
  }

  static fs::path sortieFile(const fs::path& dir, int id, std::size_t sortie, const char* ext) {
    return dir / ("uav-" + std::to_string(id) + "-sortie-" + std::to_string(sortie + 1) + ext);
  }

  static void expectAtHome(const json& params, const ExpectedUav& u, const std::string& what) {
    EXPECT_NEAR(params[4].get<double>(), u.home_lon_lat[1], kDegTol) << what << ": latitude";
    EXPECT_NEAR(params[5].get<double>(), u.home_lon_lat[0], kDegTol) << what << ": longitude";
  }

  /// Checks the take-off and landing items of one .plan, field by field, for `vehicle`.
  void expectTakeOffAndLanding(const json& plan, const ExpectedUav& u, std::size_t sortie,
                               const std::string& vehicle) const {
    const std::string what =
        "UAV " + std::to_string(u.id) + " sortie " + std::to_string(sortie + 1) + " as " + vehicle;
    const bool fixed_wing = vehicle == "fixed-wing";
    const json& m = plan["mission"];
    EXPECT_EQ(m["vehicleType"], fixed_wing ? 1 : 2) << what;
    EXPECT_DOUBLE_EQ(m["cruiseSpeed"].get<double>(), u.speed_mps) << what;
    EXPECT_DOUBLE_EQ(m["hoverSpeed"].get<double>(), u.speed_mps) << what;
    EXPECT_NEAR(m["plannedHomePosition"][0].get<double>(), u.home_lon_lat[1], kDegTol) << what;
    EXPECT_NEAR(m["plannedHomePosition"][1].get<double>(), u.home_lon_lat[0], kDegTol) << what;
    const json& items = m["items"];
    ASSERT_EQ(items.size(), u.sortie_waypoints[sortie] + (fixed_wing ? 3 : 2))
        << what << ": take-off, one per waypoint, (DO_LAND_START,) NAV_LAND";
    for (std::size_t i = 0; i < items.size(); ++i) {
      EXPECT_EQ(items[i]["doJumpId"], static_cast<int>(i) + 1) << what;
      EXPECT_EQ(items[i]["frame"], kFrameRelativeAlt) << what;
      EXPECT_EQ(items[i]["type"], "SimpleItem") << what;
      ASSERT_EQ(items[i]["params"].size(), 7u) << what;
    }
    const json& takeoff = items.front();
    EXPECT_EQ(takeoff["command"], kNavTakeoff) << what;
    const json& tp = takeoff["params"];
    EXPECT_DOUBLE_EQ(tp[0].get<double>(), fixed_wing ? 15.0 : 0.0) << what << ": pitch";
    EXPECT_DOUBLE_EQ(tp[1].get<double>(), 0.0) << what;
    EXPECT_DOUBLE_EQ(tp[2].get<double>(), 0.0) << what;
    EXPECT_TRUE(tp[3].is_null()) << what << ": yaw unset";
    expectAtHome(tp, u, what + " take-off");
    EXPECT_DOUBLE_EQ(tp[6].get<double>(), items[1]["params"][6].get<double>())
        << what << ": climbs to the first waypoint's altitude";
    EXPECT_EQ(items[1]["command"], kNavWaypoint) << what;
    expectAtHome(items[1]["params"], u, what + " first waypoint");
    const json& land = items.back();
    EXPECT_EQ(land["command"], kNavLand) << what;
    const json& lp = land["params"];
    EXPECT_DOUBLE_EQ(lp[0].get<double>(), 0.0) << what << ": abort altitude default";
    EXPECT_DOUBLE_EQ(lp[1].get<double>(), 0.0) << what << ": no precision landing";
    EXPECT_DOUBLE_EQ(lp[2].get<double>(), 0.0) << what;
    EXPECT_TRUE(lp[3].is_null()) << what << ": yaw unset";
    expectAtHome(lp, u, what + " landing");
    EXPECT_DOUBLE_EQ(lp[6].get<double>(), 0.0) << what << ": on the ground at home";
    EXPECT_DOUBLE_EQ(land["Altitude"].get<double>(), 0.0) << what;
    const json& before = items[items.size() - 2];
    const json& last_waypoint = items[items.size() - (fixed_wing ? 3 : 2)];
    EXPECT_EQ(last_waypoint["command"], kNavWaypoint) << what;
    expectAtHome(last_waypoint["params"], u, what + " last waypoint");
    if (fixed_wing) {
      EXPECT_EQ(before["command"], kDoLandStart) << what;
      const json& dp = before["params"];
      for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(dp[i].get<double>(), 0.0) << what;
      expectAtHome(dp, u, what + " DO_LAND_START");
      EXPECT_DOUBLE_EQ(dp[6].get<double>(), last_waypoint["params"][6].get<double>())
          << what << ": the landing starts at the last waypoint";
    }
    for (const auto& it : items) {
      EXPECT_NE(it["command"], kNavReturnToLaunch) << what << ": lands instead";
      if (!fixed_wing) {
        EXPECT_NE(it["command"], kDoLandStart) << what;
      }
    }
  }

  TempDir scratch;
  fs::path mission_dir;
  std::vector<ExpectedUav> uavs;
  RunResult last;
  int exports = 0;
};

TEST_F(ExportSorties, TheMissionHasBothVehicleTypesAndSeveralSortiesThatLand) {
  std::set<std::string> vehicles;
  std::size_t sorties = 0;
  for (const auto& u : uavs) {
    vehicles.insert(u.vehicle);
    sorties += u.sortie_waypoints.size();
    EXPECT_GE(u.sortie_waypoints.size(), 2u) << "UAV " << u.id;
    EXPECT_TRUE(u.landed.back()) << "UAV " << u.id;
  }
  EXPECT_EQ(vehicles, (std::set<std::string>{"fixed-wing", "multirotor"}));
  EXPECT_GT(sorties, uavs.size());
}

TEST_F(ExportSorties, PlanWritesOnePlanPerSortieIntoTheMissionFolder) {
  std::set<std::string> expected;
  for (const auto& u : uavs) {
    for (std::size_t s = 0; s < u.sortie_waypoints.size(); ++s) {
      expected.insert(sortieFile("", u.id, s, ".plan").string());
    }
  }
  EXPECT_EQ(fileNames(mission_dir, ".plan"), expected);
  for (const auto& u : uavs) {
    for (std::size_t s = 0; s < u.sortie_waypoints.size(); ++s) {
      if (!u.landed[s]) continue;
      expectTakeOffAndLanding(readJsonFile(sortieFile(mission_dir, u.id, s, ".plan")), u, s,
                              u.vehicle);
    }
  }
}

TEST_F(ExportSorties, EachSortieTakesOffAndLandsAtHomeWithItsVehicleTypesItems) {
  const fs::path out = exportTo("plan", {"--firmware", "ardupilot"});
  for (const auto& u : uavs) {
    for (std::size_t s = 0; s < u.sortie_waypoints.size(); ++s) {
      ASSERT_TRUE(u.landed[s]) << "UAV " << u.id << " sortie " << s + 1;
      const json plan = readJsonFile(sortieFile(out, u.id, s, ".plan"));
      EXPECT_EQ(plan["mission"]["firmwareType"], 3);
      expectTakeOffAndLanding(plan, u, s, u.vehicle);
    }
  }
}

TEST_F(ExportSorties, VehicleOptionOverridesTheMissionForEveryUav) {
  for (const std::string vehicle : {"multirotor", "fixed-wing"}) {
    const fs::path out = exportTo("plan", {"--vehicle", vehicle});
    for (const auto& u : uavs) {
      for (std::size_t s = 0; s < u.sortie_waypoints.size(); ++s) {
        expectTakeOffAndLanding(readJsonFile(sortieFile(out, u.id, s, ".plan")), u, s, vehicle);
      }
    }
  }
}

TEST_F(ExportSorties, LandingInAmslFrameIsAtTheGroundOfHome) {
  const fs::path out = exportTo("plan", {"--altitude-frame", "amsl"});
  for (const auto& u : uavs) {
    const json m = readJsonFile(sortieFile(out, u.id, 0, ".plan"))["mission"];
    const json& land = m["items"].back();
    EXPECT_EQ(land["command"], kNavLand);
    EXPECT_EQ(land["frame"], 0) << "MAV_FRAME_GLOBAL";
    EXPECT_DOUBLE_EQ(land["params"][6].get<double>(), m["plannedHomePosition"][2].get<double>())
        << "UAV " << u.id;
  }
}

TEST_F(ExportSorties, WplWritesOneFilePerSortieEndingInTheLanding) {
  const fs::path out = exportTo("wpl");
  std::size_t files = 0;
  for (const auto& u : uavs) {
    for (std::size_t s = 0; s < u.sortie_waypoints.size(); ++s, ++files) {
      const auto lines = splitLines(readFile(sortieFile(out, u.id, s, ".waypoints")));
      const bool fixed_wing = u.vehicle == "fixed-wing";
      ASSERT_EQ(lines.size(), 3 + u.sortie_waypoints[s] + (fixed_wing ? 2 : 1))
          << "header, home, take-off, waypoints, (DO_LAND_START,) NAV_LAND";
      const auto home = splitFields(lines[1], '\t');
      const auto takeoff = splitFields(lines[2], '\t');
      const auto land = splitFields(lines.back(), '\t');
      EXPECT_EQ(takeoff[3], std::to_string(kNavTakeoff));
      EXPECT_EQ(land[3], std::to_string(kNavLand));
      EXPECT_EQ(land[2], std::to_string(kFrameRelativeAlt));
      for (const auto& row : {home, takeoff, land}) {
        EXPECT_NEAR(std::stod(row[8]), u.home_lon_lat[1], kDegTol);
        EXPECT_NEAR(std::stod(row[9]), u.home_lon_lat[0], kDegTol);
      }
      EXPECT_DOUBLE_EQ(std::stod(land[10]), 0.0);
      if (fixed_wing) {
        EXPECT_EQ(splitFields(lines[lines.size() - 2], '\t')[3], std::to_string(kDoLandStart));
      }
    }
  }
  EXPECT_EQ(fileNames(out, ".waypoints").size(), files);
}

TEST_F(ExportSorties, CsvCarriesGroupVehicleAndSortiePerWaypoint) {
  const auto lines = splitLines(readFile(exportTo("csv") / "mission.csv"));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0],
            "uav,seq,time_s,x,y,lat,lon,alt_amsl_m,alt_above_home_m,ground_m,group,vehicle,sortie");
  std::size_t row = 1;
  for (const auto& u : uavs) {
    for (std::size_t s = 0; s < u.sortie_waypoints.size(); ++s) {
      for (std::size_t k = 0; k < u.sortie_waypoints[s]; ++k, ++row) {
        ASSERT_LT(row, lines.size());
        const auto f = splitFields(lines[row]);
        ASSERT_EQ(f.size(), 13u) << lines[row];
        EXPECT_EQ(std::stoi(f[0]), u.id);
        EXPECT_EQ(f[10], u.vehicle) << "the group is named after its vehicle here";
        EXPECT_EQ(f[11], u.vehicle);
        EXPECT_EQ(std::stoul(f[12]), s + 1);
      }
    }
  }
  EXPECT_EQ(row, lines.size());
}

TEST_F(ExportSorties, GeoJsonKeepsOneTrackPerUavWithItsGroupAndSortiePerVertex) {
  const json fc = readJsonFile(exportTo("geojson") / "mission.geojson");
  std::size_t paths = 0;
  for (const auto& f : fc["features"]) {
    const json& p = f["properties"];
    if (p["kind"] != "uav_path") continue;
    const ExpectedUav& u = uavs.at(paths++);
    EXPECT_EQ(p["uav"], u.id);
    EXPECT_EQ(p["group"], u.vehicle);
    EXPECT_EQ(p["vehicle"], u.vehicle);
    EXPECT_EQ(p["sorties"], u.sortie_waypoints.size());
    std::vector<int> expected;
    for (std::size_t s = 0; s < u.sortie_waypoints.size(); ++s) {
      expected.insert(expected.end(), u.sortie_waypoints[s], static_cast<int>(s) + 1);
    }
    EXPECT_EQ(p["sortie_per_vertex"].get<std::vector<int>>(), expected);
    EXPECT_EQ(f["geometry"]["coordinates"].size(), expected.size());
  }
  EXPECT_EQ(paths, uavs.size());
}

TEST_F(ExportSorties, GpxHasOneSegmentPerSortie) {
  const fs::path out = exportTo("gpx");
  registerGdal();
  GDALDatasetH ds = GDALOpenEx((out / "mission.gpx").c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY,
                               nullptr, nullptr, nullptr);
  ASSERT_NE(ds, nullptr);
  OGRLayerH tracks = GDALDatasetGetLayerByName(ds, "tracks");
  ASSERT_NE(tracks, nullptr);
  OGR_L_ResetReading(tracks);
  std::size_t u = 0;
  for (OGRFeatureH f; (f = OGR_L_GetNextFeature(tracks)) != nullptr; ++u) {
    OGRGeometryH g = OGR_F_GetGeometryRef(f);
    ASSERT_LT(u, uavs.size());
    ASSERT_EQ(OGR_G_GetGeometryCount(g), static_cast<int>(uavs[u].sortie_waypoints.size()));
    for (int s = 0; s < OGR_G_GetGeometryCount(g); ++s) {
      EXPECT_EQ(OGR_G_GetPointCount(OGR_G_GetGeometryRef(g, s)),
                static_cast<int>(uavs[u].sortie_waypoints[static_cast<std::size_t>(s)]));
    }
    const std::string desc = OGR_F_GetFieldAsString(f, OGR_F_GetFieldIndex(f, "desc"));
    EXPECT_NE(desc.find("group " + uavs[u].vehicle), std::string::npos) << desc;
    OGR_F_Destroy(f);
  }
  EXPECT_EQ(u, uavs.size());
  GDALClose(ds);
}

TEST_F(ExportSorties, KmlHasAFolderAndALineWidthPerGroupAndAPlacemarkPerSortie) {
  const fs::path out = exportTo("kml");
  const std::string text = readFile(out / "mission.kml");
  std::map<std::string, std::set<std::string>> widths;  // group → line widths of its UAVs
  for (const auto& u : uavs) {
    const std::string style = "<Style id=\"uav-" + std::to_string(u.id) + "\">";
    const auto at = text.find(style);
    ASSERT_NE(at, std::string::npos) << style;
    const auto w = text.find("<width>", at) + 7;
    widths[u.vehicle].insert(text.substr(w, text.find('<', w) - w));
  }
  ASSERT_EQ(widths.size(), 2u);
  EXPECT_EQ(widths["fixed-wing"].size(), 1u) << "one style per group";
  EXPECT_EQ(widths["multirotor"].size(), 1u) << "one style per group";
  EXPECT_NE(*widths["fixed-wing"].begin(), *widths["multirotor"].begin());
  registerGdal();
  GDALDatasetH ds = GDALOpenEx((out / "mission.kml").c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY,
                               nullptr, nullptr, nullptr);
  ASSERT_NE(ds, nullptr);
  EXPECT_EQ(GDALDatasetGetLayerByName(ds, "UAV paths"), nullptr) << "folders per group instead";
  for (const std::string group : {"fixed-wing", "multirotor"}) {
    OGRLayerH layer = GDALDatasetGetLayerByName(ds, group.c_str());
    ASSERT_NE(layer, nullptr) << group;
    std::size_t expected = 0;
    for (const auto& u : uavs) expected += u.vehicle == group ? u.sortie_waypoints.size() : 0;
    EXPECT_EQ(OGR_L_GetFeatureCount(layer, TRUE), static_cast<GIntBig>(expected)) << group;
    OGR_L_ResetReading(layer);
    OGRFeatureH f = OGR_L_GetNextFeature(layer);
    ASSERT_NE(f, nullptr);
    EXPECT_NE(
        std::string(OGR_F_GetFieldAsString(f, OGR_F_GetFieldIndex(f, "Name"))).find(", sortie 1"),
        std::string::npos);
    OGR_F_Destroy(f);
  }
  GDALClose(ds);
}

TEST_F(ExportSorties, SummaryNamesGroupAndSortiesAndCountsNoLegBetweenSorties) {
  exportTo("csv");
  for (const auto& u : uavs) {
    std::size_t waypoints = 0;
    for (const std::size_t n : u.sortie_waypoints) waypoints += n;
    // A leg joins two waypoints of one sortie: none from a landing to the next take-off.
    const std::string line = "  UAV " + std::to_string(u.id) + " (Working, group " + u.vehicle +
                             ", " + u.vehicle + ", " + std::to_string(u.sortie_waypoints.size()) +
                             " sorties, " + std::to_string(u.sortie_waypoints.size()) +
                             " landed at home): " + std::to_string(waypoints) + " waypoints, " +
                             std::to_string(waypoints - u.sortie_waypoints.size()) + " legs, ";
    EXPECT_NE(last.out.find(line), std::string::npos) << line << "\n" << last.out;
  }
  EXPECT_NE(last.out.find("altitude: planned 400.0 m (fixed-wing), 150.0 m (multirotor) above "
                          "ground level"),
            std::string::npos)
      << last.out;
}

// --- a mission that states no groups, sorties or vehicle: the files of before ---

class ExportWithoutGroups : public ::testing::Test {
 protected:
  TempDir scratch;
};

TEST_F(ExportWithoutGroups, PlanFilesArePerUavEndInRtlAndTakeTheVehicleOption) {
  const fs::path dir = sampleMissionDir();
  ASSERT_FALSE(dir.empty());
  const json mission = readJsonFile(dir / "mission.json");
  ASSERT_FALSE(mission["scenario"].contains("groups"));
  ASSERT_FALSE(mission["scenario"].contains("vehicle"));
  std::set<std::string> expected;
  for (const auto& u : mission["uavs"]) {
    if (!u["waypoints"].empty())
      expected.insert("uav-" + std::to_string(u["id"].get<int>()) + ".plan");
  }
  EXPECT_EQ(fileNames(dir, ".plan"), expected);
  for (const auto& [vehicle, type] :
       {std::pair<std::string, int>{"", 1}, {"multirotor", 2}, {"fixed-wing", 1}}) {
    const fs::path out = scratch / ("plan-" + vehicle);
    std::vector<std::string> args{"export", dir.string(), "--format",
                                  "plan",   "--out",      out.string()};
    if (!vehicle.empty()) args.insert(args.end(), {"--vehicle", vehicle});
    const RunResult r = deroa(scratch, args);
    ASSERT_EQ(r.exit_code, 0) << describe(r);
    EXPECT_EQ(r.out.find("sortie"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("group"), std::string::npos) << r.out;
    EXPECT_EQ(fileNames(out, ".plan"), expected);
    for (const std::string& name : expected) {
      const json m = readJsonFile(out / name)["mission"];
      EXPECT_EQ(m["vehicleType"], type) << name << " --vehicle '" << vehicle << "'";
      EXPECT_EQ(m["items"].front()["command"], kNavTakeoff) << name;
      EXPECT_EQ(m["items"].back()["command"], kNavReturnToLaunch) << name;
      for (const auto& it : m["items"]) {
        EXPECT_NE(it["command"], kNavLand) << name;
        EXPECT_NE(it["command"], kDoLandStart) << name;
      }
    }
  }
}

TEST_F(ExportWithoutGroups, AFleetVehicleStatedInTheMissionIsTheDefault) {
  std::string yaml = readFile(fs::path(DEROA_SAMPLES) / "andorra" / "mission.yaml");
  const auto at = yaml.find("fleet:\n");
  ASSERT_NE(at, std::string::npos);
  yaml.insert(at + 7, "  vehicle: multirotor\n");
  const fs::path dir = plannedMissionDir("multirotor-fleet", yaml);
  ASSERT_FALSE(dir.empty());
  const json plan = readJsonFile(dir / "uav-1.plan");
  EXPECT_EQ(plan["mission"]["vehicleType"], 2) << "the mission's fleet.vehicle";
  EXPECT_DOUBLE_EQ(plan["mission"]["items"][0]["params"][0].get<double>(), 0.0);
  EXPECT_EQ(plan["mission"]["items"].back()["command"], kNavReturnToLaunch);
  const fs::path out = scratch / "fixed";
  const RunResult r = deroa(scratch, {"export", dir.string(), "--format", "plan", "--vehicle",
                                      "fixed-wing", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_EQ(readJsonFile(out / "uav-1.plan")["mission"]["vehicleType"], 1) << "--vehicle wins";
}

}  // namespace
}  // namespace deroa::test
