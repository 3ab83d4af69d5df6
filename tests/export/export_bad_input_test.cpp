// SPDX-License-Identifier: MIT
// Checked before anything is exported: a leg crossing an obstacle, a missing or
// corrupt mission folder, an unknown format, a map without CRS and an unwritable output all end
// with one clear line and a non-zero exit, and leave no file behind (STYLE.md §9).
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "deroa/export/formats.hpp"
#include "deroa/export/mission_export.hpp"
#include "deroa/geometry/error.hpp"
#include "deroa/planner/mission_document.hpp"

#include "export_test_support.hpp"

namespace deroa::test {
namespace {

using nlohmann::json;

class ExportBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path sample = sampleMissionDir();
    ASSERT_FALSE(sample.empty());
    copyMission(sample, mission);
  }
  RunResult exportMission(const std::vector<std::string>& extra) {
    std::vector<std::string> args{"export"};
    args.insert(args.end(), extra.begin(), extra.end());
    return deroa(scratch, args);
  }
  void editJson(const std::string& file, const std::function<void(json&)>& edit) {
    json j = readJsonFile(mission / file);
    edit(j);
    writeFile(mission / file, j.dump(1));
  }

  TempDir scratch;
  fs::path mission = scratch / "mission";
  fs::path out = scratch / "exported";
};

TEST_F(ExportBadInput, LegCrossingAnObstacleIsRefusedNamingUavAndLeg) {
  // A 20 m square obstacle on the middle of the first UAV's first leg.
  const json w = readJsonFile(mission / "mission.json")["uavs"][0]["waypoints"];
  ASSERT_GE(w.size(), 2u);
  const double x = 0.5 * (w[0]["x"].get<double>() + w[1]["x"].get<double>());
  const double y = 0.5 * (w[0]["y"].get<double>() + w[1]["y"].get<double>());
  editJson("map.json", [&](json& m) {
    m["obstacles"].push_back(
        {{"outer", {{x - 10, y - 10}, {x + 10, y - 10}, {x + 10, y + 10}, {x - 10, y + 10}}},
         {"holes", json::array()}});
  });
  const int id = readJsonFile(mission / "mission.json")["uavs"][0]["id"].get<int>();
  const RunResult r = exportMission({mission.string(), "--format", "plan", "--out", out.string()});
  expectCleanFailure(r, {"mission.json", "UAV " + std::to_string(id), "leg 1", "obstacle"}, out);

  // Without --out the mission folder is the target: nothing new may appear there either.
  const RunResult r2 = exportMission({mission.string(), "--format", "kml"});
  expectCleanFailure(r2, {"UAV " + std::to_string(id)}, mission / "mission.kml");
}

TEST_F(ExportBadInput, SafetyMarginLargerThanTheClearanceIsRefused) {
  const RunResult r = exportMission(
      {mission.string(), "--format", "geojson", "--out", out.string(), "--margin-m", "100000"});
  expectCleanFailure(r, {"safety margin of 100000 m"}, out);
}

TEST_F(ExportBadInput, MissingMissionFolderNamesIt) {
  const fs::path missing = scratch / "no-such-mission";
  const RunResult r = exportMission({missing.string(), "--format", "csv", "--out", out.string()});
  expectCleanFailure(r, {missing.string(), "not found"}, out);
}

TEST_F(ExportBadInput, CorruptMissionJsonNamesTheFile) {
  const std::string text = readFile(mission / "mission.json");
  writeFile(mission / "mission.json", text.substr(0, text.size() / 2));
  const RunResult r = exportMission({mission.string(), "--format", "csv", "--out", out.string()});
  expectCleanFailure(r, {(mission / "mission.json").string(), "not valid JSON"}, out);
}

TEST_F(ExportBadInput, MissionJsonWithoutWaypointsNamesTheKey) {
  editJson("mission.json", [](json& m) { m["uavs"][1].erase("waypoints"); });
  const RunResult r = exportMission({mission.string(), "--format", "gpx", "--out", out.string()});
  expectCleanFailure(r, {"mission.json", "uavs[1].waypoints"}, out);
}

TEST_F(ExportBadInput, MissingMapJsonSaysToPlanAgain) {
  fs::remove(mission / "map.json");
  const RunResult r = exportMission({mission.string(), "--format", "kml", "--out", out.string()});
  expectCleanFailure(r, {"map.json", "deroa plan"}, out);
}

TEST_F(ExportBadInput, MapWithoutCrsCannotBeGeoreferenced) {
  editJson("map.json", [](json& m) { m["crs_wkt"] = ""; });
  const RunResult r = exportMission({mission.string(), "--format", "kml", "--out", out.string()});
  expectCleanFailure(r, {"map.json", "no CRS"}, out);
}

TEST_F(ExportBadInput, UnknownFormatIsAUsageError) {
  const RunResult r = exportMission({mission.string(), "--format", "shp", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_NE(r.err.find("shp"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ExportBadInput, NonFiniteOrAbsurdHomeAltitudeIsAUsageError) {
  for (const char* alt : {"nan", "inf", "-1e9", "1e9"}) {
    const RunResult r = exportMission(
        {mission.string(), "--format", "plan", "--home-alt-m", alt, "--out", out.string()});
    EXPECT_EQ(r.exit_code, 2) << alt << ": " << describe(r);
    EXPECT_NE(r.err.find("--home-alt-m"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << alt;
  }
}

TEST_F(ExportBadInput, UnwritableOutputLeavesNothing) {
  const fs::path blocker = scratch / "a-file";
  writeFile(blocker, "not a folder");
  const fs::path target = blocker / "sub";
  const RunResult r =
      exportMission({mission.string(), "--format", "wpl", "--out", target.string()});
  expectCleanFailure(r, {target.string()}, target);
  EXPECT_EQ(readFile(blocker), "not a folder");
  const RunResult r2 =
      exportMission({mission.string(), "--format", "wpl", "--out", blocker.string()});
  EXPECT_EQ(r2.exit_code, 1) << describe(r2);
  EXPECT_EQ(readFile(blocker), "not a folder");
}

// --- in process, on a hand-made mission: the check itself and the clearance figure ---

// A 30 × 30 grid of 100 m whose cell centres lie on whole hundreds of metres: x = 371000 +
// 100 k, y = 4713100 + 100 k. kX, kY: a point 50 m west and south of the south-west centre.
constexpr double kX = 371000.0, kY = 4713000.0;

json handMadeGrid() {
  return {{"rows", 30}, {"cols", 30}, {"cell_size_m", 100.0}, {"origin_xy", {370950.0, 4716050.0}}};
}

json handMadeMap() {
  // One 200 m square obstacle, x ∈ [372000, 372200], y ∈ [4714000, 4714200].
  json map;
  map["format"] = "deroa-map/1";
  map["crs_wkt"] = epsgWkt(32631);
  map["grid"] = handMadeGrid();
  const double x0 = kX + 1000, y0 = kY + 1000;
  map["obstacles"] =
      json::array({{{"outer", {{x0, y0}, {x0 + 200, y0}, {x0 + 200, y0 + 200}, {x0, y0 + 200}}},
                    {"holes", json::array()}}});
  return map;
}

/// A mission whose UAVs fly straight legs between the given cell centres; each UAV's cell track
/// steps diagonally, then straight, from one waypoint's cell to the next, at 15 m/s.
json handMadeMission(const std::vector<std::vector<std::array<double, 2>>>& paths) {
  constexpr double kSpeed = 15.0, kCell = 100.0;
  json m;
  m["format"] = "deroa-mission/1";
  m["grid"] = handMadeGrid();
  m["scenario"] = {
      {"altitude_m", 120.0}, {"speed_mps", kSpeed}, {"duration_s", 600.0}, {"seed", 1}};
  json uavs = json::array();
  int id = 1;
  for (const auto& p : paths) {
    json track = json::array();
    json w = json::array();
    double t = 0.0;
    int row = 0, col = 0;
    auto stepTo = [&](int r, int c) {
      int heading = 0;  // of the step arriving here: 0 = north, clockwise in 45 deg steps
      if (!track.empty()) {
        t += std::hypot(r - row, c - col) * kCell / kSpeed;
        heading = static_cast<int>(std::lround(std::atan2(c - col, row - r) / (M_PI / 4) + 8)) % 8;
      }
      row = r;
      col = c;
      track.push_back({{"t_s", t},
                       {"row", r},
                       {"col", c},
                       {"heading", heading},
                       {"x", 370950.0 + (c + 0.5) * kCell},
                       {"y", 4716050.0 - (r + 0.5) * kCell}});
    };
    for (const auto& q : p) {
      const int r = static_cast<int>(std::lround((4716000.0 - q[1]) / kCell));
      const int c = static_cast<int>(std::lround((q[0] - 371000.0) / kCell));
      if (track.empty()) stepTo(r, c);
      while (row != r || col != c) stepTo(row + (r > row) - (r < row), col + (c > col) - (c < col));
      w.push_back({{"t_s", t},
                   {"x", q[0]},
                   {"y", q[1]},
                   {"row", r},
                   {"col", c},
                   {"track_index", track.size() - 1}});
    }
    uavs.push_back({{"id", id++},
                    {"status", "Working"},
                    {"failure_time_s", nullptr},
                    {"turns_after_simplification", 0},
                    {"turns_before_simplification", 0},
                    {"path_length_m", 0.0},
                    {"track", track},
                    {"waypoints", w}});
  }
  m["uavs"] = uavs;
  return m;
}

/// The export of a hand-made mission on handMadeMap(), as `deroa export` prepares it.
exporter::ExportMission prepare(const json& mission, const exporter::ExportOptions& o) {
  return exporter::prepareExport(
      planner::readMissionDocument(mission, handMadeMap(), nullptr, "hand"), o);
}

TEST(ExportCheck, CrossingLegThrowsNamingUavAndLeg) {
  const double x = kX, y = kY;
  const json mission = handMadeMission({
      {{x + 500, y + 500}, {x + 500, y + 2500}},                       // clear of the square
      {{x + 500, y + 500}, {x + 800, y + 1100}, {x + 1500, y + 1100}}  // leg 2 crosses it
  });
  try {
    prepare(mission, {});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("UAV 2: leg 2"), std::string::npos) << what;
    EXPECT_NE(what.find("nothing exported"), std::string::npos) << what;
  }
}

TEST(ExportCheck, MinimumClearanceIsTheDistanceToTheNearestObstacle) {
  const double x = kX, y = kY;
  const json mission = handMadeMission({
      {{x + 500, y + 500}, {x + 500, y + 2500}},  // 500 m west of the square
      {{x + 900, y + 1500}, {x + 1100, y + 1500}, {x + 1100, y + 2500}},  // 300 m north
  });
  const exporter::ExportMission m = prepare(mission, {});
  ASSERT_EQ(m.uavs.size(), 2u);
  EXPECT_NEAR(m.uavs[0].min_clearance_m, 500.0, 1e-6);
  EXPECT_NEAR(m.uavs[1].min_clearance_m, 300.0, 1e-6);
  EXPECT_NE(exporter::clearanceSummary(m).find("UAV 2 (Working): 3 waypoints, 2 legs, minimum "
                                               "clearance to the nearest obstacle 300.0 m"),
            std::string::npos)
      << exporter::clearanceSummary(m);
  // A margin of 400 m refuses UAV 2 (300 m away) but would pass UAV 1 (500 m away).
  exporter::ExportOptions o;
  o.margin_m = 400.0;
  try {
    prepare(mission, o);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("UAV 2"), std::string::npos) << e.what();
  }
}

// Expects preparing `mission` and rendering it as a .plan to throw an InputError containing
// every one of `words`.
void expectRefused(const json& mission, const exporter::ExportOptions& o,
                   const std::vector<std::string>& words) {
  try {
    const exporter::ExportMission m = prepare(mission, o);
    exporter::renderFormat(m, exporter::ExportFormat::Plan, o);
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    for (const auto& w : words)
      EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what();
  }
}

TEST(ExportAltitude, AglWithoutDemFliesAboveHomeAndNeedsHomeForAmsl) {
  const double x = kX, y = kY;
  const json mission = handMadeMission({{{x + 500, y + 500}, {x + 500, y + 2500}}});
  const exporter::ExportMission rel = prepare(mission, {});
  for (const auto& w : rel.uavs[0].waypoints) {
    ASSERT_TRUE(w.altitude_above_home_m);
    EXPECT_DOUBLE_EQ(*w.altitude_above_home_m, 120.0);
    EXPECT_FALSE(w.altitude_amsl_m) << "no DEM and no home altitude: AMSL unknown";
  }
  EXPECT_NE(exporter::clearanceSummary(rel).find("terrain assumed flat"), std::string::npos);
  exporter::ExportOptions amsl;
  amsl.altitude_frame = exporter::AltitudeFrame::Amsl;
  expectRefused(mission, amsl, {"UAV 1", "--altitude-frame amsl", "--home-alt-m"});
  amsl.home_altitude_amsl_m = 500.0;
  const exporter::ExportMission a = prepare(mission, amsl);
  for (const auto& w : a.uavs[0].waypoints) EXPECT_DOUBLE_EQ(*w.altitude_amsl_m, 620.0);
}

TEST(ExportAltitude, AmslMissionFliesConstantAndIsRefusedBelowTheGround) {
  const double x = kX, y = kY;
  json mission = handMadeMission({{{x + 500, y + 500}, {x + 500, y + 1500}, {x + 1500, y + 1500}}});
  mission["scenario"]["altitude_reference"] = "amsl";
  mission["scenario"]["altitude_m"] = 1000.0;
  auto& w = mission["uavs"][0]["waypoints"];
  w[0]["ground_m"] = 400.0;
  w[0]["leg_max_ground_m"] = 700.0;
  w[1]["ground_m"] = 700.0;
  w[1]["leg_max_ground_m"] = 900.0;
  w[2]["ground_m"] = 650.0;
  const exporter::ExportMission m = prepare(mission, {});
  const auto& u = m.uavs[0];
  ASSERT_TRUE(u.home_amsl_m);
  EXPECT_DOUBLE_EQ(*u.home_amsl_m, 400.0) << "home = DEM at the first waypoint";
  for (const auto& p : u.waypoints) {
    EXPECT_DOUBLE_EQ(*p.altitude_amsl_m, 1000.0);
    EXPECT_DOUBLE_EQ(*p.altitude_above_home_m, 600.0);
  }
  ASSERT_TRUE(u.min_ground_clearance_m);
  EXPECT_DOUBLE_EQ(*u.min_ground_clearance_m, 100.0) << "1000 m over the 900 m ridge of leg 2";
  w[1]["leg_max_ground_m"] = 1040.0;
  expectRefused(mission, {}, {"UAV 1: leg 2", "40.0 m below", "nothing exported"});
}

TEST(ExportAltitude, AWaypointOnNodataFliesAboveTheGroundOfItsLegs) {
  const double x = kX, y = kY;
  json mission = handMadeMission({{{x + 500, y + 500}, {x + 500, y + 1500}, {x + 1500, y + 1500}}});
  auto& w = mission["uavs"][0]["waypoints"];
  w[0]["ground_m"] = 400.0;
  w[0]["leg_max_ground_m"] = 800.0;
  w[1]["leg_max_ground_m"] = 700.0;  // waypoint 2 sits on a DEM void: no ground_m
  w[2]["ground_m"] = 650.0;
  const exporter::ExportMission m = prepare(mission, {});
  const auto& p = m.uavs[0].waypoints;
  EXPECT_DOUBLE_EQ(*p[1].altitude_amsl_m, 800.0 + 120.0) << "h above the higher of its legs";
  EXPECT_DOUBLE_EQ(*p[1].altitude_above_home_m, 800.0 + 120.0 - 400.0);
  EXPECT_DOUBLE_EQ(*m.uavs[0].min_ground_clearance_m, 120.0);
}

TEST(ExportAltitude, AmslMissionWithoutDemNeedsTheHomeAltitudeForRelativeFrames) {
  const double x = kX, y = kY;
  json mission = handMadeMission({{{x + 500, y + 500}, {x + 500, y + 2500}}});
  mission["scenario"]["altitude_reference"] = "amsl";
  expectRefused(mission, {}, {"UAV 1", "take-off point", "--home-alt-m"});
  // What deroa plan writes by default: the GeoJSON (2-D) stays, the .plan files are left out.
  const exporter::DefaultExports d = exporter::defaultPlanExports(
      planner::readMissionDocument(mission, handMadeMap(), nullptr, "hand"));
  ASSERT_EQ(d.files.size(), 1u);
  EXPECT_EQ(d.files[0].name, "mission.geojson");
  EXPECT_NE(d.problem.find("--home-alt-m"), std::string::npos) << d.problem;
  const json fc = json::parse(d.files[0].text);
  const json& first = fc["features"][0]["geometry"]["coordinates"][0];
  ASSERT_EQ(first.size(), 3u) << "an AMSL mission knows its AMSL altitude";
  EXPECT_DOUBLE_EQ(first[2].get<double>(), 120.0);
  mission["scenario"]["altitude_reference"] = "sea";
  expectRefused(mission, {}, {"scenario.altitude_reference", "\"sea\""});
}

TEST(ExportAltitude, LegsStayWithinTheClimbLimitAtTheLeastRaise) {
  // A UAV zig-zagging over random ground; every waypoint is h above the highest ground of its
  // legs, then raised just enough that no leg is steeper than fleet.max_climb_deg. Reference:
  // z'_k = max_j (z_j - tan(limit) * |s_j - s_k|), s the distance along the path.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ground(300.0, 900.0);
  std::vector<std::array<double, 2>> path;
  for (int k = 0; k < 12; ++k) path.push_back({kX + 300 + 200 * (k % 2), kY + 300 + 200 * k});
  for (const double limit : {5.0, 12.0, 30.0}) {
    for (int trial = 0; trial < 20; ++trial) {
      json mission = handMadeMission({path});
      mission["scenario"]["max_climb_deg"] = limit;
      auto& w = mission["uavs"][0]["waypoints"];
      for (auto& p : w) p["ground_m"] = p["leg_max_ground_m"] = ground(rng);
      w.back().erase("leg_max_ground_m");
      const std::size_t n = w.size();
      std::vector<double> base(n), s(n, 0.0);
      for (std::size_t k = 0; k < n; ++k) {
        double g = w[k]["leg_max_ground_m"].is_number() ? w[k]["leg_max_ground_m"].get<double>()
                                                        : w[k]["ground_m"].get<double>();
        if (k > 0) g = std::max(g, w[k - 1]["leg_max_ground_m"].get<double>());
        base[k] = std::max(g, w[k]["ground_m"].get<double>()) + 120.0;
        if (k > 0) {
          s[k] = s[k - 1] + std::hypot(path[k][0] - path[k - 1][0], path[k][1] - path[k - 1][1]);
        }
      }
      const exporter::ExportMission m = prepare(mission, {});
      const auto& got = m.uavs[0].waypoints;
      const double slope = std::tan(limit * M_PI / 180.0);
      int raised = 0;
      for (std::size_t k = 0; k < n; ++k) {
        double want = base[k];
        for (std::size_t j = 0; j < n; ++j)
          want = std::max(want, base[j] - slope * std::abs(s[j] - s[k]));
        ASSERT_NEAR(*got[k].altitude_amsl_m, want, 1e-6) << "limit " << limit << ", waypoint " << k;
        raised += want > base[k] + 1e-9 ? 1 : 0;
      }
      EXPECT_EQ(m.uavs[0].raised_for_climb, raised);
      ASSERT_TRUE(m.uavs[0].steepest_leg_deg);
      EXPECT_LE(std::abs(*m.uavs[0].steepest_leg_deg), limit + 1e-6);
    }
  }
  // 90 degrees: no limit, every waypoint h above the highest ground of its legs.
  json mission = handMadeMission({path});
  mission["scenario"]["max_climb_deg"] = 90;
  for (auto& p : mission["uavs"][0]["waypoints"]) p["ground_m"] = 500.0;
  mission["uavs"][0]["waypoints"][5]["ground_m"] = 900.0;
  const exporter::ExportMission m = prepare(mission, {});
  EXPECT_EQ(m.uavs[0].raised_for_climb, 0);
  EXPECT_DOUBLE_EQ(*m.uavs[0].waypoints[4].altitude_amsl_m, 620.0);
  EXPECT_DOUBLE_EQ(*m.uavs[0].waypoints[5].altitude_amsl_m, 1020.0);
  mission["scenario"]["max_climb_deg"] = 0;
  expectRefused(mission, {}, {"scenario.max_climb_deg", "(0, 90]"});
}

TEST(ExportCheck, NoFlyPolygonsAreExportedCounterClockwiseInWgs84) {
  const double x = kX, y = kY;
  const exporter::ExportMission m =
      prepare(handMadeMission({{{x + 500, y + 500}, {x + 500, y + 2500}}}), {});
  ASSERT_EQ(m.no_fly.size(), 1u);
  double a = 0;
  const auto& r = m.no_fly[0].outer;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const auto& p = r[i];
    const auto& q = r[(i + 1) % r.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  EXPECT_GT(a, 0.0);
  ASSERT_EQ(m.search_area.size(), 1u);  // the map extent
  EXPECT_EQ(m.search_area[0].outer.size(), 32u);
}

// --- every waypoint on the map, in its cell, on its track; times forward ---

struct PathEdit {
  std::string name;
  std::function<void(json& uav)> edit;
  std::vector<std::string> words;
};

class ExportPathCheck : public ::testing::TestWithParam<PathEdit> {};

TEST_P(ExportPathCheck, InconsistentPathIsRefusedNamingUavAndPoint) {
  // UAV 2 flies three legs; the edit breaks one thing about it.
  json mission = handMadeMission(
      {{{kX + 500, kY + 500}, {kX + 500, kY + 2500}},
       {{kX + 300, kY + 300}, {kX + 300, kY + 800}, {kX + 800, kY + 800}, {kX + 800, kY + 2000}}});
  ASSERT_NO_THROW(prepare(mission, {}));
  GetParam().edit(mission["uavs"][1]);
  try {
    prepare(mission, {});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    for (const auto& w : GetParam().words) {
      EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what();
    }
  }
}

// Inserts a terrain-following waypoint halfway along leg 2 (waypoint 2 at (kX + 300, kY + 800)
// to waypoint 3 at (kX + 800, kY + 800), track indices 5 → 10), `off_leg_m` north of it.
void addFollowingWaypoint(json& u, double off_leg_m, int track_index) {
  json w = u["waypoints"][1];
  w["x"] = kX + 550.0;
  w["y"] = kY + 800.0 + off_leg_m;
  w["col"] = 6;
  w["t_s"] =
      0.5 * (u["waypoints"][1]["t_s"].get<double>() + u["waypoints"][2]["t_s"].get<double>());
  w["track_index"] = track_index;
  w["terrain_following"] = true;
  u["waypoints"].insert(u["waypoints"].begin() + 2, w);
}

INSTANTIATE_TEST_SUITE_P(
    Edits, ExportPathCheck,
    ::testing::Values(
        PathEdit{"NonFinite",
                 [](json& u) { u["waypoints"][1]["y"] = 1e300; },
                 {"UAV 2, waypoint 2", "outside the map"}},
        PathEdit{"OffTheMap",
                 [](json& u) { u["waypoints"][2]["x"] = kX - 2000.0; },
                 {"UAV 2, waypoint 3", "uavs[1].waypoints[2]", "outside the map"}},
        PathEdit{"NotInItsCell",
                 [](json& u) { u["waypoints"][1]["x"] = kX + 700.0; },
                 {"UAV 2, waypoint 2", "not in its cell"}},
        PathEdit{"NotOnItsTrackPoint",
                 [](json& u) {
                   u["waypoints"][1]["t_s"] = u["waypoints"][1]["t_s"].get<double>() + 1.0;
                 },
                 {"UAV 2, waypoint 2", "not the track point it names"}},
        PathEdit{"TimeBackwards",
                 [](json& u) { u["waypoints"][2]["t_s"] = 1.0; },
                 {"UAV 2, waypoint 3", "not after the previous waypoint"}},
        PathEdit{"TrackIndexBackwards",
                 [](json& u) { u["waypoints"][2]["track_index"] = 1; },
                 {"UAV 2, waypoint 3", "track_index 1"}},
        PathEdit{"TrackIndexOffTheTrack",
                 [](json& u) { u["waypoints"][2]["track_index"] = 999; },
                 {"UAV 2, waypoint 3", "not a point of the track"}},
        PathEdit{"FirstWaypointNotTheStart",
                 [](json& u) { u["waypoints"].erase(u["waypoints"].begin()); },
                 {"UAV 2, waypoint 1", "first waypoint must be the track's first point"}},
        PathEdit{"LastWaypointNotTheEnd",
                 [](json& u) { u["waypoints"].erase(u["waypoints"].end() - 1); },
                 {"UAV 2, waypoint 3", "last waypoint must be the track's last point"}},
        PathEdit{"TrackPointOffTheMap",
                 [](json& u) { u["track"][0]["row"] = -1; },
                 {"UAV 2, track point 0", "uavs[1].track[0]", "off the map"}},
        PathEdit{"TrackPointNotACellCentre",
                 [](json& u) { u["track"][3]["x"] = kX + 333.0; },
                 {"UAV 2, track point 3", "not the centre of its cell"}},
        PathEdit{"TrackJump",
                 [](json& u) {
                   u["track"][3]["col"] = u["track"][3]["col"].get<int>() + 2;
                   u["track"][3]["x"] = u["track"][3]["x"].get<double>() + 200.0;
                 },
                 {"UAV 2, track point 3", "not a neighbour"}},
        PathEdit{"TrackHeadingNotItsStep",
                 [](json& u) { u["track"][2]["heading"] = 6; },
                 {"UAV 2, track point 2", "heading 6 is not the direction of the step"}},
        PathEdit{"TrackTimeBackwards",
                 [](json& u) { u["track"][4]["t_s"] = 0.5; },
                 {"UAV 2, track point 4", "not after the previous point"}},
        PathEdit{"TrackAfterTheMissionEnd",
                 [](json& u) { u["track"].back()["t_s"] = 1e6; },
                 {"UAV 2, track point", "after the end of the mission"}},
        PathEdit{"FollowingWaypointOffItsLeg",
                 [](json& u) { addFollowingWaypoint(u, 40.0, 5); },
                 {"UAV 2, waypoint 3",
                  "terrain-following waypoint off the leg from waypoint 2 "
                  "to waypoint 4"}},
        PathEdit{"FollowingWaypointWithAnotherLegsIndex",
                 [](json& u) { addFollowingWaypoint(u, 0.0, 7); },
                 {"UAV 2, waypoint 3", "track_index of the leg's first waypoint (5)"}}),
    [](const ::testing::TestParamInfo<PathEdit>& p) { return p.param.name; });

TEST(ExportPathCheck, FollowingWaypointOnItsLegIsAccepted) {
  json mission = handMadeMission(
      {{{kX + 300, kY + 300}, {kX + 300, kY + 800}, {kX + 800, kY + 800}, {kX + 800, kY + 2000}}});
  addFollowingWaypoint(mission["uavs"][0], 0.0, 5);
  const exporter::ExportMission m = prepare(mission, {});
  EXPECT_EQ(m.uavs[0].waypoints.size(), 5u);
}

}  // namespace
}  // namespace deroa::test
