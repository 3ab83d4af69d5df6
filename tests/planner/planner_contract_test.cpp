// SPDX-License-Identifier: MIT
// One contract, every planner (manif-style): the same constraints hold whichever per-UAV
// optimizer runs inside the DMPC loop.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/planner/lawnmower_planner.hpp"
#include "deroa/planner/planner.hpp"
#include "deroa/planner/planner_registry.hpp"
#include "deroa/planner/trajectory.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

TimedPath pathOf(const UavResult& u) {
  TimedPath p;
  for (const auto& t : u.track) {
    p.push_back({t.time_s, t.xy.x(), t.xy.y()});
  }
  return p;
}

/// The heading change from a to b in 45° steps, 0..4.
int headingChange(int a, int b) {
  const int d = ((b - a) % kHeadingCount + kHeadingCount) % kHeadingCount;
  return std::min(d, kHeadingCount - d);
}

int reversals(const UavResult& u) {
  int n = 0;
  for (std::size_t k = 1; k < u.track.size(); ++k) {
    n += headingChange(u.track[k - 1].heading, u.track[k].heading) == 4 ? 1 : 0;
  }
  return n;
}

class PlannerContract : public ::testing::TestWithParam<std::string> {};

void checkContract(const PlanningMap& map, const MissionConfig& cfg, const MissionResult& r) {
  const auto& spec = map.prior.spec();
  ASSERT_EQ(static_cast<int>(r.uavs.size()), cfg.uav_count);
  for (const auto& u : r.uavs) {
    ASSERT_FALSE(u.track.empty());
    for (std::size_t k = 0; k < u.track.size(); ++k) {
      const auto& p = u.track[k];
      ASSERT_TRUE(spec.contains(p.cell)) << "UAV " << u.id << " left the map at step " << k;
      EXPECT_EQ(map.obstacle(p.cell), 0) << "UAV " << u.id << " entered an obstacle";
      EXPECT_LE(p.time_s, r.duration_s + 1e-9);
      if (k == 0) {
        continue;
      }
      const auto& q = u.track[k - 1];
      EXPECT_LE(headingChange(q.heading, p.heading), cfg.turns.maxTurn())
          << "UAV " << u.id << " turned beyond fleet.max_turn_deg at step " << k;
      EXPECT_EQ(p.cell.row - q.cell.row, kHeadingDRow[p.heading]);
      EXPECT_EQ(p.cell.col - q.cell.col, kHeadingDCol[p.heading]);
    }
  }
  for (const auto& a : r.uavs) {
    for (const auto& b : r.uavs) {
      if (a.id < b.id) {
        EXPECT_GE(pathMinDistance(pathOf(a), pathOf(b)), cfg.separation_m - 1e-6)
            << "UAVs " << a.id << " and " << b.id;
      }
    }
  }
}

TEST_P(PlannerContract, ConstraintsHoldOverRandomSeeds) {
  for (std::uint64_t seed = 11; seed <= 15; ++seed) {
    const PlanningMap map = test::randomMap(40, 45, seed, 6, 5);
    MissionConfig cfg = test::smallConfig(5, seed);
    cfg.planner.kind = GetParam();
    cfg.start_heading = static_cast<int>(seed % 8);
    cfg.separation_m = 2500.0;
    if (seed % 2 == 0) {
      cfg.fault_mode = FaultMode::Random;
      cfg.fault_rate_per_hour = 0.5;
    }
    SCOPED_TRACE(GetParam() + " seed " + std::to_string(seed));
    const MissionResult r = planMission(map, cfg);
    checkContract(map, cfg, r);
    EXPECT_EQ(r.config.planner.kind, GetParam());
  }
}

TEST_P(PlannerContract, TurnsStayWithinTheLargestTurn) {
  const PlanningMap map = test::randomMap(40, 45, 17, 6, 5);
  for (const int m : {1, 2, 3, 4}) {
    MissionConfig cfg = test::smallConfig(4, 17);
    cfg.planner.kind = GetParam();
    cfg.turns = TurnSet(m);
    cfg.separation_m = 2500.0;
    SCOPED_TRACE(GetParam() + " max turn " + std::to_string(45 * m));
    const MissionResult r = planMission(map, cfg);
    checkContract(map, cfg, r);
    int largest = 0;
    for (const auto& u : r.uavs) {
      for (std::size_t k = 1; k < u.track.size(); ++k) {
        largest = std::max(largest, headingChange(u.track[k - 1].heading, u.track[k].heading));
      }
    }
    if (GetParam() != "lawnmower" && m > 1) {  // the lawnmower turns ±45° only, by design
      EXPECT_GT(largest, 1) << "never turned more than 45 degrees";
    }
  }
}

TEST_P(PlannerContract, ReversalLeadsOutOfADeadEndCorridor) {
  // A corridor one cell wide from west to east, closed at both ends: with ±45° the UAV flies to
  // an end and is boxed in; a multirotor (180°) reverses there and sweeps back.
  const geometry::GridSpec spec = test::makeSpec(3, 30);
  PlanningMap map;
  map.prior = geometry::Raster<float>(spec, 0.0F);
  map.obstacle = geometry::Raster<std::uint8_t>(spec, 1);
  for (int c = 0; c < 30; ++c) {
    map.obstacle(1, c) = 0;
    map.prior(1, c) = 0.5F;
  }
  MissionConfig cfg = test::smallConfig(1, 3);
  cfg.planner.kind = GetParam();
  cfg.starts = {{1, 15}};
  cfg.start_heading = 2;      // east
  cfg.sensor_radius_m = 0.0;  // the cell below: only flying back sees the other half
  cfg.duration_s = 40.0 * 60.0;
  const MissionResult boxed = planMission(map, cfg);
  EXPECT_TRUE(boxed.uavs[0].stopped_early);
  cfg.turns = TurnSet(4);
  const MissionResult r = planMission(map, cfg);
  checkContract(map, cfg, r);
  EXPECT_FALSE(r.uavs[0].stopped_early);
  EXPECT_GE(reversals(r.uavs[0]), 1);
  // A search pattern around a datum (the corridor's middle) zigzags about it, reversing at every
  // leg, and covers its neighbourhood first: in 40 min less than the boxed run to the east end.
  // DEROA guided by the expanding square follows it where the reward ties (a cell is a cell).
  const bool around_datum = GetParam() == "expanding-square" || GetParam() == "sector" ||
                            GetParam() == "rings" || GetParam() == "deroa-spiral";
  if (!around_datum) {
    EXPECT_GT(r.metrics.coverage, boxed.metrics.coverage + 0.2);  // boxed: the east half
  }
}

TEST_P(PlannerContract, FleetWithoutSeparationStartsFromOneCell) {
  const PlanningMap map = test::randomMap(30, 30, 6, 4, 2);
  MissionConfig cfg = test::smallConfig(5, 6);
  cfg.planner.kind = GetParam();
  cfg.separation_m = 0.0;
  cfg.turns = TurnSet(4);
  const MissionResult r = planMission(map, cfg);
  checkContract(map, cfg, r);
  for (const auto& u : r.uavs) {
    EXPECT_EQ(u.track.front().cell, r.uavs.front().track.front().cell) << "UAV " << u.id;
    EXPECT_GT(u.track.size(), 10U) << "UAV " << u.id;
  }
}

TEST_P(PlannerContract, CrowdedStartKeepsSeparation) {
  const PlanningMap map = test::randomMap(30, 30, 9, 3, 2);
  MissionConfig cfg = test::smallConfig(8, 4);
  cfg.planner.kind = GetParam();
  cfg.separation_m = 3000.0;
  cfg.comm_range_m = 12000.0;
  cfg.duration_s = 45.0 * 60.0;
  checkContract(map, cfg, planMission(map, cfg));
}

TEST_P(PlannerContract, SameSeedSameResult) {
  const PlanningMap map = test::randomMap(35, 35, 5, 5, 3);
  MissionConfig cfg = test::smallConfig(4, 77);
  cfg.planner.kind = GetParam();
  const MissionResult a = planMission(map, cfg);
  const MissionResult b = planMission(map, cfg);
  EXPECT_EQ(test::missionJsonOf(a).dump(), test::missionJsonOf(b).dump());
  EXPECT_EQ(test::missionJsonOf(a)["scenario"].value("planner", defaultPlannerName()), GetParam());
}

TEST_P(PlannerContract, CoversSomethingAndLookaheadPlannersFlyTheWholeMission) {
  const PlanningMap map = test::randomMap(40, 40, 3, 5, 2);
  MissionConfig cfg = test::smallConfig(3, 5);
  cfg.planner.kind = GetParam();
  const MissionResult r = planMission(map, cfg);
  EXPECT_GT(r.metrics.coverage, 0.05);
  if (GetParam() == "greedy") {
    return;  // GS looks one step ahead only and may box itself in at the map edge (by design)
  }
  for (const auto& u : r.uavs) {
    EXPECT_FALSE(u.stopped_early) << "UAV " << u.id;
  }
}

INSTANTIATE_TEST_SUITE_P(AllPlanners, PlannerContract, ::testing::ValuesIn(plannerNames()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string name = param_info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// --- planner-specific behaviour -------------------------------------------------------------

TEST(PlannerBaselines, PsoSpendsTheSameFitnessCallsAsDe) {
  const PlanningMap map = test::randomMap(40, 40, 8, 5, 0);
  MissionConfig cfg = test::smallConfig(1, 3);
  cfg.planner.horizon = 14;  // 3^14 > 2^20: no cache, so every call is an evaluation
  cfg.duration_s = 20.0 * 60.0;
  cfg.planner.kind = "deroa";
  const MissionResult de = planMission(map, cfg);
  cfg.planner.kind = "pso";
  const MissionResult pso = planMission(map, cfg);
  const std::int64_t per_cycle =
      static_cast<std::int64_t>(cfg.planner.de.population) * (cfg.planner.de.generations + 1);
  EXPECT_EQ(de.metrics.timing.reward_evaluations, per_cycle * de.metrics.timing.planning_calls);
  EXPECT_EQ(pso.metrics.timing.reward_evaluations, per_cycle * pso.metrics.timing.planning_calls);
  EXPECT_EQ(plannerJson(cfg)["fitness_calls_per_cycle"], per_cycle);
}

TEST(PlannerBaselines, LawnmowerStripsPartitionTheColumnsAndSweepsAreSwathApart) {
  const PlanningMap map = test::randomMap(40, 60, 2, 3, 0);
  MissionConfig cfg = test::smallConfig(3, 1);
  cfg.sensor_radius_m = 2500.0;  // swath 2R = 5 cells
  WorldModel world(map.prior, map.obstacle, cfg.detection);
  FootprintTables tables(footprintShape(cfg), 1000.0);
  LawnmowerPlanner mower(test::plannerSetup(map, world, tables, cfg));
  int next = 0;
  std::vector<std::pair<int, int>> strips;
  for (int i = 0; i < 3; ++i) {
    strips.push_back(mower.strip(i));
  }
  std::sort(strips.begin(), strips.end());
  for (const auto& s : strips) {
    EXPECT_EQ(s.first, next);
    next = s.second;
  }
  EXPECT_EQ(next, 60);
  for (int i = 0; i < 3; ++i) {
    const auto& segs = mower.segments(i);
    ASSERT_FALSE(segs.empty());
    for (std::size_t k = 1; k < segs.size(); ++k) {
      const int gap = std::abs(segs[k].col - segs[k - 1].col);
      EXPECT_LE(gap, 5);
      EXPECT_TRUE(segs[k].from != segs[k - 1].from);  // alternate north/south
    }
  }
}

TEST(PlannerBaselines, GreedyOnlyScoresThreeTurnsPerCycle) {
  const PlanningMap map = test::randomMap(30, 30, 4, 4, 0);
  MissionConfig cfg = test::smallConfig(2, 9);
  cfg.planner.kind = "greedy";
  const MissionResult r = planMission(map, cfg);
  EXPECT_EQ(r.metrics.timing.reward_evaluations, 3 * r.metrics.timing.planning_calls);
}

TEST(PlannerConfig, PlannerKindAndPsoParametersParse) {
  const MissionConfig c = parseMissionConfig(
      "planner: {kind: pso, pso: {inertia: 0.5, cognitive: 1.2, social: 1.8}}\n", "t.yaml");
  EXPECT_EQ(c.planner.kind, "pso");
  EXPECT_DOUBLE_EQ(c.planner.pso.inertia, 0.5);
  EXPECT_DOUBLE_EQ(c.planner.pso.cognitive, 1.2);
  EXPECT_DOUBLE_EQ(c.planner.pso.social, 1.8);
  EXPECT_THROW(parseMissionConfig("planner: {kind: astar}\n", "t.yaml"), InputError);
  EXPECT_THROW(parseMissionConfig("planner: {pso: {speed: 1}}\n", "t.yaml"), InputError);
}

}  // namespace
}  // namespace deroa::planner
