// SPDX-License-Identifier: MIT
// Mixed fleets that come home: over random missions no UAV ever ends a step unable to fly back
// to its base within its endurance less the reserve (a naive breadth-first reference for the
// way home), every sortie starts and ends at the base, and a one-group fleet plans exactly as
// the same fleet without groups.
#include <cmath>
#include <deque>
#include <limits>

#include <gtest/gtest.h>

#include "deroa/planner/mission_setup.hpp"
#include "deroa/planner/planner.hpp"
#include "deroa/planner/return_field.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

using test::randomMap;
using test::smallConfig;

/// The shortest flight home over enterable cells in cell lengths, by brute force: repeated
/// relaxation of every cell until nothing changes (Bellman–Ford), independent of Dijkstra.
std::vector<double> naiveDistances(const PlanningMap& map, geometry::Cell home) {
  const geometry::GridSpec& spec = map.prior.spec();
  std::vector<double> d(static_cast<std::size_t>(spec.cellCount()),
                        std::numeric_limits<double>::infinity());
  d[static_cast<std::size_t>(home.row * spec.cols + home.col)] = 0.0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) {
        if (map.obstacle(r, c) != 0) continue;
        double& here = d[static_cast<std::size_t>(r * spec.cols + c)];
        for (int h = 0; h < kHeadingCount; ++h) {
          const int nr = r + kHeadingDRow[h], nc = c + kHeadingDCol[h];
          if (nr < 0 || nc < 0 || nr >= spec.rows || nc >= spec.cols) continue;
          if (map.obstacle(nr, nc) != 0) continue;
          const double via = d[static_cast<std::size_t>(nr * spec.cols + nc)] +
                             (isDiagonal(h) ? std::sqrt(2.0) : 1.0);
          if (via < here - 1e-12) {
            here = via;
            changed = true;
          }
        }
      }
    }
  }
  return d;
}

TEST(ReturnField, MatchesABruteForceShortestFlightAroundObstacles) {
  int fields = 0, reached = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const PlanningMap map = randomMap(23, 29, seed, 3, 6);
    const geometry::Cell home{11, 14};
    if (map.obstacle(home) != 0) continue;
    ++fields;
    const ReturnField field(map.obstacle, home, StepTime::Distance);
    const std::vector<double> naive = naiveDistances(map, home);
    for (int r = 0; r < 23; ++r) {
      for (int c = 0; c < 29; ++c) {
        const double want = naive[static_cast<std::size_t>(r * 29 + c)];
        const double got = field.distance({r, c});
        if (std::isinf(want)) {
          EXPECT_TRUE(std::isinf(got)) << r << "," << c;
        } else {
          EXPECT_NEAR(got, want, 1e-9) << r << "," << c;
          // Descending the field reaches home in exactly that distance.
          geometry::Cell at{r, c};
          double flown = 0.0;
          while (const auto h = field.headingHome(at)) {
            at = {at.row + kHeadingDRow[*h], at.col + kHeadingDCol[*h]};
            ASSERT_EQ(map.obstacle(at), 0);
            flown += isDiagonal(*h) ? std::sqrt(2.0) : 1.0;
          }
          EXPECT_EQ(at, home);
          EXPECT_NEAR(flown, want, 1e-9);
          ++reached;
        }
      }
    }
  }
  EXPECT_GE(fields, 3);
  EXPECT_GT(reached, fields * 400);
}

/// A random mixed, returning fleet on a random map with obstacles.
MissionConfig randomReturningFleet(std::uint64_t seed, const geometry::GridSpec& spec) {
  Rng rng(seed * 7919);
  MissionConfig c = smallConfig(1, seed);
  c.return_to_base = true;
  c.turnaround_s = 60.0 * uniformIndex(rng, 8);  // 0 too: no immediate take-off loops
  c.duration_s = 60.0 * (60 + uniformIndex(rng, 60));
  c.planner.kind = uniformIndex(rng, 2) == 0 ? "deroa" : "greedy";
  const int groups = 1 + uniformIndex(rng, 3);
  c.uav_count = 0;
  for (int g = 0; g < groups; ++g) {
    VehicleGroup v;
    v.name = "g" + std::to_string(g);
    v.count = 1 + uniformIndex(rng, 2);
    v.vehicle = uniformIndex(rng, 2) == 0 ? VehicleType::FixedWing : VehicleType::Multirotor;
    v.speed_mps = (40.0 + 60.0 * uniform01(rng)) / 3.6;
    v.altitude_m = 500.0;
    v.turns = TurnSet(1 + uniformIndex(rng, 2));
    v.endurance_s = 60.0 * (20 + uniformIndex(rng, 40));
    v.reserve_s = 60.0 * uniformIndex(rng, 5);
    v.turnaround_s = c.turnaround_s;
    v.sensor_radius_m = 500.0 + 1500.0 * uniform01(rng);
    v.bases = {{spec.minX() + spec.width() * uniform01(rng),
                spec.minY() + spec.height() * uniform01(rng)}};
    c.uav_count += v.count;
    c.groups.push_back(v);
  }
  return c;
}

TEST(ReturnToBase, NoStepEverLeavesAUavUnableToComeHomeAndEverySortieEndsThere) {
  int missions = 0, sorties = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const PlanningMap map = randomMap(30, 30, seed, 4, 4);
    const geometry::GridSpec& spec = map.prior.spec();
    const MissionConfig config = randomReturningFleet(seed, spec);
    MissionSetup setup;
    try {
      setup = setUpMission(config, map, "m.yaml");
    } catch (const InputError&) {
      continue;  // a random base in an obstacle: a refused mission, checked elsewhere
    }
    const MissionResult r = planMission(setup);
    ++missions;
    for (const UavResult& u : r.uavs) {
      const MissionConfig v = groupConfig(config, u.group);
      const geometry::Cell home = setup.homes[static_cast<std::size_t>(u.id - 1)];
      const std::vector<double> dist = naiveDistances(map, home);
      ASSERT_FALSE(u.sorties.empty()) << "UAV " << u.id;
      for (const Sortie& s : u.sorties) {
        ++sorties;
        const TrackPoint& takeoff = u.track[static_cast<std::size_t>(s.first)];
        const TrackPoint& landing = u.track[static_cast<std::size_t>(s.last)];
        EXPECT_EQ(takeoff.cell, home) << "UAV " << u.id << " sortie " << takeoff.sortie;
        EXPECT_EQ(landing.cell, home) << "UAV " << u.id << " sortie " << takeoff.sortie;
        EXPECT_TRUE(s.landed);
        EXPECT_LE(landing.time_s - takeoff.time_s, v.endurance_s - v.reserve_s + 1e-6)
            << "UAV " << u.id << " sortie " << takeoff.sortie;
        for (int k = s.first; k <= s.last; ++k) {
          const TrackPoint& p = u.track[static_cast<std::size_t>(k)];
          const double home_s =
              dist[static_cast<std::size_t>(p.cell.row * spec.cols + p.cell.col)] * spec.cell_size /
              v.speed_mps;
          ASSERT_LE(p.time_s - takeoff.time_s + home_s, v.endurance_s - v.reserve_s + 1e-6)
              << "UAV " << u.id << " at track point " << k << " could not fly home in time";
          ASSERT_EQ(map.obstacle(p.cell), 0);
        }
        if (s.first > 0) {  // a later sortie takes off after the turnaround
          EXPECT_GE(takeoff.time_s - u.track[static_cast<std::size_t>(s.first - 1)].time_s,
                    v.turnaround_s - 1e-6);
        }
      }
    }
  }
  EXPECT_GE(missions, 8);
  EXPECT_GT(sorties, missions * 2);  // the short endurances force several sorties
}

TEST(FleetGroups, OneGroupPlansExactlyAsTheSameFleetWithoutGroups) {
  const PlanningMap map = randomMap(30, 30, 3, 5, 2);
  MissionConfig flat = smallConfig(3, 9);
  flat.speed_mps = 70.0 / 3.6;
  flat.altitude_m = 800.0;
  flat.turns = TurnSet(2);
  flat.bases = {{map.prior.spec().minX() + 12000.0, map.prior.spec().minY() + 15000.0}};
  MissionConfig grouped = flat;
  VehicleGroup g;
  g.name = "all";
  g.count = 3;
  g.speed_mps = flat.speed_mps;
  g.altitude_m = flat.altitude_m;
  g.turns = flat.turns;
  g.endurance_s = flat.endurance_s;
  g.reserve_s = flat.reserve_s;
  g.turnaround_s = flat.turnaround_s;
  g.sensor_radius_m = flat.sensor_radius_m;
  grouped.groups = {g};
  for (const char* kind : {"deroa", "pso", "greedy", "lawnmower"}) {
    flat.planner.kind = grouped.planner.kind = kind;
    const nlohmann::json a = test::missionJsonOf(planMission(map, flat));
    const nlohmann::json b = test::missionJsonOf(planMission(map, grouped));
    EXPECT_EQ(a["uavs"], b["uavs"]) << kind;
    EXPECT_EQ(a["targets"], b["targets"]) << kind;
  }
}

TEST(FleetGroups, EachGroupFliesItsOwnSpeedFootprintAndTurns) {
  const PlanningMap map = randomMap(40, 40, 5, 5, 0);
  MissionConfig c = smallConfig(1, 4);
  c.uav_count = 4;
  VehicleGroup fast;
  fast.name = "fast";
  fast.count = 2;
  fast.vehicle = VehicleType::FixedWing;
  fast.speed_mps = 100.0 / 3.6;
  fast.sensor_radius_m = 2500.0;
  VehicleGroup slow = fast;
  slow.name = "slow";
  slow.vehicle = VehicleType::Multirotor;
  slow.speed_mps = 40.0 / 3.6;
  slow.sensor_radius_m = 700.0;
  slow.turns = TurnSet(2);
  c.groups = {fast, slow};
  const MissionResult r = planMission(map, c);
  ASSERT_EQ(r.uavs.size(), 4u);
  ASSERT_EQ(r.footprints.size(), 2u);
  EXPECT_DOUBLE_EQ(r.footprints[0].semi_major_m, 2500.0);
  EXPECT_DOUBLE_EQ(r.footprints[1].semi_major_m, 700.0);
  for (const UavResult& u : r.uavs) {
    EXPECT_EQ(u.group, u.id <= 2 ? 0 : 1);
    const double speed = u.group == 0 ? fast.speed_mps : slow.speed_mps;
    for (std::size_t k = 1; k < u.track.size(); ++k) {
      const TrackPoint& a = u.track[k - 1];
      const TrackPoint& b = u.track[k];
      EXPECT_NEAR(b.time_s - a.time_s, stepLength(b.heading, 1000.0) / speed, 1e-6);
      int turn = std::abs(b.heading - a.heading);
      turn = std::min(turn, kHeadingCount - turn);
      EXPECT_LE(turn, u.group == 0 ? 1 : 2) << "UAV " << u.id;
    }
  }
  // The slow group's path is shorter in the same time.
  EXPECT_GT(r.uavs[0].path_length_m, 2.0 * r.uavs[3].path_length_m);
}

}  // namespace
}  // namespace deroa::planner
