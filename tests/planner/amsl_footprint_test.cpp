// SPDX-License-Identifier: MIT
// AMSL missions over an elevation band: the footprint comes from the mean height above the
// ground, and an altitude below the highest enterable ground + margin is refused.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/planner/dmpc.hpp"
#include "deroa/planner/planner.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

constexpr double kTan30 = 0.57735026918962573;

PlanningMap flatMap(float ground_m) {
  PlanningMap map;
  const geometry::GridSpec spec = test::makeSpec(20, 20, 200.0);
  map.prior = geometry::Raster<float>(spec, 0.3F);
  map.obstacle = geometry::Raster<std::uint8_t>(spec, 0);
  map.elevation = geometry::Raster<float>(spec, ground_m);
  return map;
}

MissionConfig amslConfig(double altitude_m) {
  MissionConfig c = test::smallConfig(2);
  c.sensor_radius_m.reset();
  c.half_angle_deg = 30.0;
  c.altitude_m = altitude_m;
  c.altitude_reference = AltitudeReference::Amsl;
  c.speed_mps = 60.0 / 3.6;
  c.duration_s = 5.0 * 60.0;
  c.separation_m = 300.0;
  c.comm_range_m = 5000.0;
  return c;
}

TEST(PlannerAmslFootprint, HeightAboveFlatGroundGivesTheRadius) {
  const PlanningMap map = flatMap(2000.0F);
  const MissionConfig amsl = amslConfig(3500.0);
  const FootprintShape s = footprintShape(amsl, map);
  EXPECT_NEAR(s.height_m, 1500.0, 1e-9);  // 3500 m AMSL − 2000 m ground
  EXPECT_NEAR(s.semi_minor_m, 1500.0 * kTan30, 1e-6);
  EXPECT_NEAR(s.semi_major_m, 1500.0 * kTan30, 1e-6);
  EXPECT_TRUE(s.height_is_mean_above_ground);
  MissionConfig agl = amsl;
  agl.altitude_reference = AltitudeReference::Agl;
  EXPECT_NEAR(footprintShape(agl, map).semi_minor_m, 3500.0 * kTan30, 1e-6);
  EXPECT_FALSE(footprintShape(agl, map).height_is_mean_above_ground);
}

TEST(PlannerAmslFootprint, MeanGroundOfEnterableCellsWithData) {
  PlanningMap map = flatMap(1000.0F);
  const int rows = map.prior.rows();
  for (int r = rows / 2; r < rows; ++r) {
    for (int c = 0; c < map.prior.cols(); ++c) {
      map.elevation(r, c) = 2000.0F;  // southern half higher: mean 1500 m
    }
  }
  map.obstacle(0, 0) = 1;
  map.elevation(0, 0) = 9000.0F;  // an obstacle: never flown over, not counted
  map.elevation(0, 1) = std::numeric_limits<float>::quiet_NaN();  // no data: not counted
  const auto g = enterableGround(map);
  ASSERT_TRUE(g.has_value());
  EXPECT_EQ(g->cells, 20 * 20 - 2);
  EXPECT_NEAR(g->mean_m, (198.0 * 1000.0 + 200.0 * 2000.0) / 398.0, 1e-9);
  EXPECT_DOUBLE_EQ(g->highest_m, 2000.0);
  EXPECT_NEAR(footprintShape(amslConfig(3000.0), map).height_m, 3000.0 - g->mean_m, 1e-9);
}

TEST(PlannerAmslFootprint, WithoutElevationBandTheAltitudeIsUsed) {
  PlanningMap map = flatMap(2000.0F);
  map.elevation = geometry::Raster<float>();
  EXPECT_FALSE(enterableGround(map).has_value());
  const FootprintShape s = footprintShape(amslConfig(3500.0), map);
  EXPECT_NEAR(s.semi_minor_m, 3500.0 * kTan30, 1e-6);
  EXPECT_FALSE(s.height_is_mean_above_ground);
  map = flatMap(std::numeric_limits<float>::quiet_NaN());  // a band without any data
  EXPECT_NEAR(footprintShape(amslConfig(3500.0), map).semi_minor_m, 3500.0 * kTan30, 1e-6);
}

TEST(PlannerAmslFootprint, AltitudeBelowHighestGroundPlusMarginIsRefused) {
  PlanningMap map = flatMap(1000.0F);
  map.elevation(7, 9) = 2000.0F;
  map.elevation(3, 3) = 5000.0F;  // inside an obstacle: ignored
  map.obstacle(3, 3) = 1;
  MissionConfig c = amslConfig(2050.0);  // margin 100 m: needs 2100 m
  const std::string e = test::validationError(c, map);
  EXPECT_NE(e.find("m.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("fleet.altitude_m"), std::string::npos) << e;
  EXPECT_NE(e.find("2000.0 m at cell [7, 9]"), std::string::npos) << e;
  EXPECT_NE(e.find("fleet.terrain_margin_m"), std::string::npos) << e;
  c.altitude_m = 2100.0;
  EXPECT_EQ(test::validationError(c, map), "");
  c.altitude_m = 500.0;  // below the ground everywhere
  EXPECT_NE(test::validationError(c, map).find("fleet.altitude_m"), std::string::npos);
  c.altitude_reference = AltitudeReference::Agl;  // AGL: 500 m above any ground
  EXPECT_EQ(test::validationError(c, map), "");
}

TEST(PlannerAmslFootprint, MissionSummaryAndScenarioNameTheHeight) {
  const PlanningMap map = flatMap(2000.0F);
  const MissionResult r = planMission(map, amslConfig(3500.0));
  EXPECT_NEAR(r.footprint.semi_minor_m, 1500.0 * kTan30, 1e-6);
  const std::string summary = summaryText(r);
  EXPECT_NE(summary.find("footprint from 1500 m mean height above the ground (AMSL mission"),
            std::string::npos)
      << summary;
  EXPECT_DOUBLE_EQ(test::missionJsonOf(r)["scenario"]["footprint_mean_height_above_ground_m"],
                   1500.0);
  EXPECT_DOUBLE_EQ(metricsToJson(r)["scenario"]["footprint_mean_height_above_ground_m"], 1500.0);
  MissionConfig agl = amslConfig(1500.0);
  agl.altitude_reference = AltitudeReference::Agl;
  const MissionResult ra = planMission(map, agl);
  EXPECT_NEAR(ra.footprint.semi_minor_m, r.footprint.semi_minor_m, 1e-9);  // same height
  EXPECT_EQ(summaryText(ra).find("footprint from"), std::string::npos);
  EXPECT_FALSE(
      test::missionJsonOf(ra)["scenario"].contains("footprint_mean_height_above_ground_m"));
}

}  // namespace
}  // namespace deroa::planner
