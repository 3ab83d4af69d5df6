// SPDX-License-Identifier: MIT
// The mission document has one owner: what it writes it reads back, and reading then writing
// again gives the same bytes; a document made in process equals the one read from its files.
#include "deroa/planner/mission_document.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "deroa/planner/planner.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

using nlohmann::json;

/// A mission on a random map with obstacles, an elevation band (so waypoints carry ground values
/// and terrain-following waypoints) and random faults, on a CRS so map.json has one.
MissionDocument plannedDocument(std::uint64_t seed) {
  PlanningMap map = test::randomMap(30, 34, seed, 5, 3, 200.0);
  geometry::GridSpec spec = map.prior.spec();
  spec.crs_wkt = "PROJCS[\"test\"]";
  map.prior = geometry::Raster<float>(spec, map.prior.mat());
  map.obstacle = geometry::Raster<std::uint8_t>(spec, map.obstacle.mat());
  map.elevation = geometry::Raster<float>(spec, 0.0F);
  Rng rng(seed);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      map.elevation(r, c) = static_cast<float>(800.0 + 40.0 * r + 300.0 * uniform01(rng));
    }
  }
  MissionConfig cfg = test::smallConfig(3, seed);
  cfg.sensor_radius_m = 300.0;
  cfg.separation_m = 300.0;
  cfg.comm_range_m = 5000.0;
  cfg.speed_mps = 15.0;
  cfg.altitude_m = 120.0;
  cfg.duration_s = 20.0 * 60.0;
  cfg.fault_mode = FaultMode::Random;
  cfg.fault_rate_per_hour = 1.5;
  if (seed >= 5) cfg.turns = TurnSet(4);  // reversals on the tracks
  if (seed == 6) cfg.step_time = StepTime::Uniform;
  const MissionResult r = planMission(map, cfg);
  return missionDocument(r, map.obstacles, "test.map", "folder");
}

TEST(MissionDocument, ReadingWhatItWroteAndWritingAgainGivesTheSameBytes) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const MissionDocument made = plannedDocument(seed);
    int following = 0;
    for (const auto& u : made.uavs) {
      for (const auto& w : u.waypoints) following += w.terrain_following ? 1 : 0;
    }
    const auto files = missionFiles(made);
    ASSERT_EQ(files.size(), 2U);
    const MissionDocument read = readMissionDocument(
        json::parse(files[0].second), json::parse(files[1].second), nullptr, "folder");
    EXPECT_EQ(missionFiles(read), files);
    // Field by field, what was made in process is what the files say.
    ASSERT_EQ(read.uavs.size(), made.uavs.size());
    for (std::size_t i = 0; i < made.uavs.size(); ++i) {
      const UavResult& a = made.uavs[i];
      const UavResult& b = read.uavs[i];
      EXPECT_EQ(a.id, b.id);
      EXPECT_EQ(a.status, b.status);
      EXPECT_EQ(a.failure_time_s, b.failure_time_s);
      ASSERT_EQ(a.track.size(), b.track.size());
      ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
      for (std::size_t k = 0; k < a.waypoints.size(); ++k) {
        EXPECT_EQ(a.waypoints[k].xy, b.waypoints[k].xy);
        EXPECT_EQ(a.waypoints[k].time_s, b.waypoints[k].time_s);
        EXPECT_EQ(a.waypoints[k].leg_max_ground_m, b.waypoints[k].leg_max_ground_m);
        EXPECT_EQ(a.waypoints[k].terrain_following, b.waypoints[k].terrain_following);
      }
    }
    EXPECT_EQ(read.spec, made.spec);
    EXPECT_EQ(read.obstacles.size(), made.obstacles.size());
    EXPECT_EQ(read.summary.duration_s, made.summary.duration_s);
    EXPECT_EQ(read.summary.max_climb_deg, made.summary.max_climb_deg);
    EXPECT_EQ(read.targets.size(), made.targets.size());
    if (seed == 1) {
      EXPECT_GT(following, 0) << "the random DEM should make terrain following";
    }
  }
}

TEST(MissionDocument, AnUnknownFormatIsRefusedNamingIt) {
  const MissionDocument made = plannedDocument(3);
  json mission = missionJson(made);
  mission["format"] = "deroa-mission/2";
  try {
    readMissionDocument(mission, mapJson(made), nullptr, "old");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("old/mission.json: not a deroa mission (expected "
                                         "\"format\": \"deroa-mission/1\")"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace deroa::planner
