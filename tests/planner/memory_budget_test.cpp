// SPDX-License-Identifier: MIT
// The planner's memory budget (mission.yaml `limits:`): estimates that grow with what
// they claim to count, and refusals naming the key, the estimate and limits.max_memory_gb.
#include "deroa/planner/memory_budget.hpp"

#include <string>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/planner/portfolio.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

std::string refusal(const MissionConfig& c, const PlanningMap& map) {
  try {
    checkPlanningMemory(c, map, "m.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlannerMemoryBudget, LimitsSectionIsReadAndChecked) {
  EXPECT_DOUBLE_EQ(parseMissionConfig("{}\n", "m.yaml").limits.max_memory_gb, 4.0);
  EXPECT_DOUBLE_EQ(
      parseMissionConfig("limits: {max_memory_gb: 0.5}\n", "m.yaml").limits.max_memory_gb, 0.5);
  for (const char* bad : {"limits: {max_memory_gb: 0}\n", "limits: {max_memory_gb: lots}\n",
                          "limits: {max_gb: 1}\n"}) {
    EXPECT_THROW(parseMissionConfig(bad, "m.yaml"), InputError) << bad;
  }
}

TEST(PlannerMemoryBudget, HugePopulationIsRefusedBeforePlanningWithTheEstimate) {
  const std::string yaml = "planner: {population: 100000000, horizon: 64}\n";
  try {
    validateConfig(parseMissionConfig(yaml, "m.yaml"), "m.yaml");
    ADD_FAILURE() << "a 10^8 × 64 population was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const char* word : {"m.yaml", "planner.population", "GB", "limits.max_memory_gb"}) {
      EXPECT_NE(msg.find(word), std::string::npos) << msg;
    }
  }
  // The same population fits a budget raised above its estimate (≈ 155 GB).
  EXPECT_NO_THROW(validateConfig(
      parseMissionConfig(yaml + "limits: {max_memory_gb: 200}\n", "m.yaml"), "m.yaml"));
  // The default population is far below the default budget.
  EXPECT_LT(optimizerMemoryBytes(MissionConfig{}), 1e6);
}

TEST(PlannerMemoryBudget, FootprintEstimateGrowsWithTheSquareOfRadiusOverCellSize) {
  const PlanningMap map = test::randomMap(10, 12, 1);  // 1 km cells
  MissionConfig c = test::smallConfig(2);
  c.sensor_radius_m = 10000.0;
  const double small = estimatePlanningMemory(c, map).footprint;
  c.sensor_radius_m = 100000.0;
  const double large = estimatePlanningMemory(c, map).footprint;
  EXPECT_NEAR(large / small, 100.0, 20.0);
  // 8 headings × ≈ π·101² offsets of 8 bytes.
  EXPECT_NEAR(large, 8 * 3.14159 * 101 * 101 * 8, 0.05 * large);
}

TEST(PlannerMemoryBudget, OversizedFootprintIsRefusedNamingTheSensorAndTheBudget) {
  const PlanningMap map = test::randomMap(10, 12, 1);
  MissionConfig c = test::smallConfig(2);
  EXPECT_EQ(refusal(c, map), "");
  c.sensor_radius_m = 2.0e7;  // 2·10⁴ cells: ≈ 80 GB of footprint tables
  const std::string msg = refusal(c, map);
  for (const char* word : {"m.yaml", "sensor footprint", "GB", "limits.max_memory_gb"}) {
    EXPECT_NE(msg.find(word), std::string::npos) << msg;
  }
  c.limits.max_memory_gb = 1000.0;
  EXPECT_EQ(refusal(c, map), "");
}

TEST(PlannerMemoryBudget, ParallelRunsMultiplyTheEstimate) {
  const PlanningMap map = test::randomMap(10, 12, 1);
  MissionConfig c = test::smallConfig(2);
  c.planner.kind = "deroa";
  const double one = estimatePlanningMemory(c, map).total();
  c.limits.max_memory_gb = 1.5 * one / 1e9;
  EXPECT_NO_THROW(checkPlanningMemory(c, map, "m.yaml", 1));
  EXPECT_THROW(checkPlanningMemory(c, map, "m.yaml", 2), InputError);
}

TEST(PlannerMemoryBudget, AutoCountsTheMissionsItHoldsAtOnce) {
  const PlanningMap map = test::randomMap(10, 12, 1);
  MissionConfig c = test::smallConfig(2);
  c.planner.kind = "auto";
  const double one = estimatePlanningMemory(c, map).total();
  c.limits.max_memory_gb = (kPortfolioMissionsInMemory - 0.5) * one / 1e9;
  try {
    checkPlanningMemory(c, map, "m.yaml", 1);
    ADD_FAILURE() << "auto's " << kPortfolioMissionsInMemory << " missions fit the budget";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planner auto holds 3 missions"), std::string::npos)
        << e.what();
  }
  c.limits.max_memory_gb = (kPortfolioMissionsInMemory + 0.5) * one / 1e9;
  EXPECT_NO_THROW(checkPlanningMemory(c, map, "m.yaml", 1));
  // With faults auto is deroa alone: one mission.
  c.fault_mode = FaultMode::Scheduled;
  c.scheduled_faults = {{1, 60.0}};
  c.limits.max_memory_gb = 1.5 * one / 1e9;
  EXPECT_NO_THROW(checkPlanningMemory(c, map, "m.yaml", 1));
}

}  // namespace
}  // namespace deroa::planner
