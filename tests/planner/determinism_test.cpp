// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "deroa/planner/planner.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

TEST(PlannerDeterminism, SameSeedGivesByteIdenticalMissionJson) {
  const PlanningMap map = test::randomMap(40, 40, 3, 6, 4);
  MissionConfig cfg = test::smallConfig(4, 17);
  cfg.fault_mode = FaultMode::Random;
  cfg.fault_rate_per_hour = 0.5;
  const MissionResult a = planMission(map, cfg);
  const MissionResult b = planMission(map, cfg);
  const std::string ja = test::missionJsonOf(a).dump(1);
  const std::string jb = test::missionJsonOf(b).dump(1);
  EXPECT_EQ(ja, jb);
  EXPECT_GT(ja.size(), 1000U);
  // Same posterior and look counts, cell for cell.
  EXPECT_EQ(cv::norm(a.posterior.mat(), b.posterior.mat(), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.looks.mat(), b.looks.mat(), cv::NORM_INF), 0.0);
  // No wall-clock time leaks into mission.json.
  EXPECT_EQ(ja.find("_ms"), std::string::npos);

  MissionConfig other = cfg;
  other.seed = 18;
  EXPECT_NE(test::missionJsonOf(planMission(map, other)).dump(1), ja);
}

}  // namespace
}  // namespace deroa::planner
