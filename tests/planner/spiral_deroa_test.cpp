// SPDX-License-Identifier: MIT
// deroa-spiral: DEROA seeded with the expanding square's next turns, ties broken towards them.
// Where no plan pays more than another (a map without probability) it flies the expanding
// square exactly; where the map pays for leaving it, it leaves it for more probability.
#include <gtest/gtest.h>

#include "deroa/planner/planner.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

TEST(SpiralDeroa, FliesTheExpandingSquareWhereEveryPlanTies) {
  for (const int uavs : {1, 3}) {
    PlanningMap map = test::randomMap(31, 31, 5, 0, 2);
    map.prior = geometry::Raster<float>(map.prior.spec(), 0.0F);  // every plan scores 0
    MissionConfig cfg = test::smallConfig(uavs, 5);
    cfg.planner.objective = Objective::Pos;
    cfg.sensor_radius_m = 400.0;
    cfg.planner.kind = "expanding-square";
    const MissionResult square = planMission(map, cfg);
    cfg.planner.kind = "deroa-spiral";
    const MissionResult guided = planMission(map, cfg);
    const auto a = test::trackCells(square);
    const auto b = test::trackCells(guided);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(a[i] == b[i]) << uavs << " UAVs, track point " << i;
    }
  }
}

TEST(SpiralDeroa, LeavesTheSquareForProbabilityItWouldNotReach) {
  // One hill of probability off the datum, out of the square's reach in the mission time: the
  // guided DEROA finds more of it than the square it is seeded with.
  const geometry::GridSpec spec = test::makeSpec(31, 31);
  PlanningMap map;
  map.prior = geometry::Raster<float>(spec, 0.01F);
  map.obstacle = geometry::Raster<std::uint8_t>(spec, 0);
  for (int r = 0; r < 31; ++r) {
    for (int c = 0; c < 31; ++c) {
      const double d2 = (r - 15.0) * (r - 15.0) + (c - 26.0) * (c - 26.0);
      map.prior(r, c) += static_cast<float>(0.9 * std::exp(-d2 / 8.0));
    }
  }
  MissionConfig cfg = test::smallConfig(1, 9);
  cfg.planner.objective = Objective::Pos;
  cfg.sensor_radius_m = 400.0;
  cfg.duration_s = 20.0 * 60.0;
  cfg.planner.pattern.datum_xy = geometry::cellCenter(spec, {15, 8});
  cfg.planner.kind = "expanding-square";
  const double square = planMission(map, cfg).metrics.discovery_probability;
  cfg.planner.kind = "deroa-spiral";
  const double guided = planMission(map, cfg).metrics.discovery_probability;
  EXPECT_GT(guided, square + 0.05) << "guided " << guided << ", square " << square;
  EXPECT_LT(guided, 1.0);
}

}  // namespace
}  // namespace deroa::planner
