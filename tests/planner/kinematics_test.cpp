// SPDX-License-Identifier: MIT
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "deroa/planner/planner.hpp"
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

/// Checks every kinematic rule; returns the smallest distance between two UAVs at equal times.
double checkKinematics(const PlanningMap& map, const MissionConfig& cfg, const MissionResult& r) {
  double closest = std::numeric_limits<double>::infinity();
  const auto& spec = map.prior.spec();
  const double straight = spec.cell_size / cfg.speed_mps;
  EXPECT_EQ(static_cast<int>(r.uavs.size()), cfg.uav_count);
  for (const auto& u : r.uavs) {
    EXPECT_FALSE(u.track.empty());
    EXPECT_DOUBLE_EQ(u.track.front().time_s, 0.0);
    EXPECT_EQ(u.track.front().heading, cfg.start_heading);
    double length = 0.0;
    if (u.track.empty()) {
      continue;
    }
    for (std::size_t k = 0; k < u.track.size(); ++k) {
      const auto& p = u.track[k];
      EXPECT_TRUE(spec.contains(p.cell)) << "UAV " << u.id << " left the map at step " << k;
      EXPECT_EQ(map.obstacle(p.cell), 0) << "UAV " << u.id << " entered an obstacle";
      EXPECT_LE(p.time_s, r.duration_s + 1e-9);
      EXPECT_TRUE(p.xy.isApprox(geometry::cellCenter(spec, p.cell)));
      if (k == 0) {
        continue;
      }
      const auto& q = u.track[k - 1];
      const int dh = ((p.heading - q.heading) % 8 + 8) % 8;
      EXPECT_LE(std::min(dh, 8 - dh), cfg.turns.maxTurn()) << "turn beyond fleet.max_turn_deg";
      EXPECT_EQ(p.cell.row - q.cell.row, kHeadingDRow[p.heading]);
      EXPECT_EQ(p.cell.col - q.cell.col, kHeadingDCol[p.heading]);
      const bool longer = p.heading % 2 == 1 && cfg.step_time == StepTime::Distance;
      const double expected = (longer ? std::sqrt(2.0) : 1.0) * straight;
      EXPECT_NEAR(p.time_s - q.time_s, expected, 1e-6) << "dishonest step time";
      length += (p.xy - q.xy).norm();
    }
    EXPECT_NEAR(u.path_length_m, length, 1e-6);
    if (u.status == UavStatus::Faulty) {
      EXPECT_TRUE(u.failure_time_s.has_value());
      EXPECT_LE(u.track.back().time_s, *u.failure_time_s);
    } else if (!u.stopped_early) {
      // Flies until no further step fits into the mission.
      EXPECT_GT(u.track.back().time_s + stepTiming(cfg, spec).seconds(1), r.duration_s);
    }
  }
  // Separation d_1 between working UAVs at equal times: each UAV's timestamps against the
  // other's track interpolated there (only where both are flying).
  for (const auto& a : r.uavs) {
    for (const auto& b : r.uavs) {
      if (a.id == b.id || b.track.size() < 1) {
        continue;
      }
      const TimedPath pb = pathOf(b);
      for (const auto& p : a.track) {
        if (p.time_s < pb.front().t || p.time_s > pb.back().t) {
          continue;
        }
        const double d = (p.xy - positionAt(pb, p.time_s)).norm();
        EXPECT_GE(d, cfg.separation_m - 1e-6)
            << "UAVs " << a.id << " and " << b.id << " at t = " << p.time_s;
      }
      // And the exact continuous minimum of the piecewise-linear motions.
      const double d_min = pathMinDistance(pathOf(a), pb);
      EXPECT_GE(d_min, cfg.separation_m - 1e-6) << "UAVs " << a.id << " and " << b.id;
      closest = std::min(closest, d_min);
    }
  }
  return closest;
}

TEST(PlannerKinematics, TracksAreFeasibleOverSeveralSeeds) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const PlanningMap map = test::randomMap(40, 45, seed, 6, 5);
    MissionConfig cfg = test::smallConfig(5, seed);
    cfg.start_heading = static_cast<int>(seed % 8);
    cfg.separation_m = 2500.0;  // several cells: separation actually binds
    const MissionResult r = planMission(map, cfg);
    SCOPED_TRACE("seed " + std::to_string(seed));
    checkKinematics(map, cfg, r);
  }
}

TEST(PlannerKinematics, CrowdedStartSeparationHolds) {
  // Many UAVs spread from one base with a large d_1 on a small map: separation is binding.
  const PlanningMap map = test::randomMap(30, 30, 9, 3, 2);
  MissionConfig cfg = test::smallConfig(8, 4);
  cfg.separation_m = 3000.0;
  cfg.comm_range_m = 12000.0;
  cfg.duration_s = 45.0 * 60.0;
  const MissionResult r = planMission(map, cfg);
  const double closest = checkKinematics(map, cfg, r);
  // The constraint is active: some pair comes within a cell and a half of d_1.
  EXPECT_LT(closest, cfg.separation_m + 1500.0);
}

TEST(PlannerKinematics, TiltedSensorStepsPerCycleAndDurationInSteps) {
  const PlanningMap map = test::randomMap(35, 30, 21, 5, 3);
  MissionConfig cfg = test::smallConfig(3, 21);
  cfg.sensor_radius_m.reset();
  cfg.altitude_m = 2000.0;
  cfg.half_angle_deg = 30.0;
  cfg.tilt_deg = 20.0;
  cfg.planner.steps_per_cycle = 2;
  cfg.duration_s.reset();
  cfg.duration_steps = 80;
  cfg.comm_range_m = 25000.0;
  const MissionResult r = planMission(map, cfg);
  EXPECT_NEAR(r.duration_s, 80 * 1000.0 / cfg.speed_mps, 1e-9);
  checkKinematics(map, cfg, r);
}

TEST(PlannerKinematics, UniformStepTimeMakesDiagonalsAsQuickAsStraightSteps) {
  const StepTiming distance{1000.0, 20.0, StepTime::Distance};
  const StepTiming uniform{1000.0, 20.0, StepTime::Uniform};
  const Pose start{{10, 10}, 0, 100.0};
  EXPECT_DOUBLE_EQ(stepPose(start, 0, distance).time_s, 150.0);
  EXPECT_DOUBLE_EQ(stepPose(start, 1, distance).time_s, 100.0 + 50.0 * std::sqrt(2.0));
  for (Turn t = -3; t <= 4; ++t) {
    EXPECT_DOUBLE_EQ(stepPose(start, t, uniform).time_s, 150.0) << "turn " << t;
  }
  const PlanningMap map = test::randomMap(35, 35, 4, 5, 3);
  MissionConfig cfg = test::smallConfig(4, 4);
  cfg.step_time = StepTime::Uniform;
  cfg.separation_m = 2500.0;
  const MissionResult r = planMission(map, cfg);
  checkKinematics(map, cfg, r);
  int diagonals = 0;
  for (const auto& u : r.uavs) {
    for (const auto& p : u.track) diagonals += p.heading % 2;
  }
  EXPECT_GT(diagonals, 0) << "no diagonal step was checked";
  EXPECT_EQ(test::missionJsonOf(r)["scenario"]["step_time"], "uniform");
}

TEST(PlannerKinematics, TurnSetsHoldTheTurnsOfEachLargestTurn) {
  const std::vector<std::vector<Turn>> sets{
      {0, -1, 1}, {0, -1, 1, -2, 2}, {0, -1, 1, -2, 2, -3, 3}, {0, -1, 1, -2, 2, -3, 3, 4}};
  for (int m = 1; m <= 4; ++m) {
    const TurnSet turns(m);
    EXPECT_EQ(std::vector<Turn>(turns.begin(), turns.end()), sets[static_cast<std::size_t>(m - 1)]);
    EXPECT_EQ(turns.maxTurnDeg(), 45 * m);
    std::set<int> headings;
    for (int d = 0; d < turns.size(); ++d) {
      const Turn t = turns.fromDigit(d);
      EXPECT_EQ(turns.digit(t), static_cast<std::size_t>(d));
      EXPECT_EQ(turns.clamp(t), t);
      headings.insert(turnedHeading(0, t));
    }
    EXPECT_EQ(static_cast<int>(headings.size()), turns.size()) << "two turns, one heading";
    EXPECT_EQ(turns.clamp(-9), turns.lowest());
    EXPECT_EQ(turns.clamp(9), m);
  }
  EXPECT_EQ(TurnSet().maxTurn(), 1);
  EXPECT_THROW(TurnSet(0), std::invalid_argument);
  EXPECT_THROW(TurnSet(5), std::invalid_argument);
}

}  // namespace
}  // namespace deroa::planner
