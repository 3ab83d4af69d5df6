// SPDX-License-Identifier: MIT
// Start placement: automatic starts can fly away; explicit starts without a first step are
// refused naming fleet.starts[i]; a UAV boxed in later is allowed.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/planner/dmpc.hpp"
#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/planner.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

/// An empty map of 200 m cells with a uniform prior.
PlanningMap openMap(int rows, int cols) {
  PlanningMap map;
  const geometry::GridSpec spec = test::makeSpec(rows, cols, 200.0);
  map.prior = geometry::Raster<float>(spec, 0.3F);
  map.obstacle = geometry::Raster<std::uint8_t>(spec, 0);
  return map;
}

void block(PlanningMap& map, int r0, int r1, int c0, int c1) {
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      map.obstacle(r, c) = 1;
      map.prior(r, c) = 0.0F;
    }
  }
}

/// 200 m cells, 60 km/h, 10 min, d_1 = 300 m (as the judge's 20-UAV reproducer).
MissionConfig fastConfig(int uavs) {
  MissionConfig c;
  c.uav_count = uavs;
  c.sensor_radius_m = 250.0;
  c.speed_mps = 60.0 / 3.6;
  c.duration_s = 10.0 * 60.0;
  c.separation_m = 300.0;
  c.comm_range_m = 3000.0;
  c.target_count = 3;
  c.planner.horizon = 6;
  c.planner.de.population = 10;
  c.planner.de.generations = 6;
  return c;
}

int freeRunAhead(const PlanningMap& map, geometry::Cell c, int heading) {
  int n = 0;
  for (;;) {
    c = {c.row + kHeadingDRow[heading], c.col + kHeadingDCol[heading]};
    if (!map.prior.spec().contains(c) || map.obstacle(c) != 0) {
      return n;
    }
    ++n;
  }
}

TEST(PlannerStartPlacement, ExplicitStartFacingTheMapEdgeIsRefused) {
  const PlanningMap map = openMap(10, 10);
  MissionConfig c = fastConfig(2);
  c.starts = {{5, 5}, {0, 0}};  // row 0 heading north: every first step leaves the map
  const std::string e = test::validationError(c, map);
  EXPECT_NE(e.find("m.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("fleet.starts[1]"), std::string::npos) << e;
  EXPECT_NE(e.find("no feasible first step"), std::string::npos) << e;
  EXPECT_NE(e.find("off the map"), std::string::npos) << e;
  c.start_heading = 4;  // heading south it can leave
  EXPECT_EQ(test::validationError(c, map), "");
}

TEST(PlannerStartPlacement, LargerTurnsGiveAStartAtTheMapEdgeAFirstStep) {
  const PlanningMap map = openMap(10, 10);
  MissionConfig c = fastConfig(1);
  c.starts = {{0, 5}};  // the top row heading north
  const std::string e = test::validationError(c, map);
  EXPECT_NE(e.find("(a step turns -45, 0 or +45 deg)"), std::string::npos) << e;
  c.turns = TurnSet(2);  // east and west are on the map
  EXPECT_EQ(test::validationError(c, map), "");
  c.starts = {{0, 0}};
  EXPECT_EQ(test::validationError(c, map), "");  // east
  c.turns = TurnSet(4);
  EXPECT_EQ(test::validationError(c, map), "");
  PlanningMap pocket = openMap(10, 10);
  block(pocket, 3, 5, 3, 7);
  pocket.obstacle(5, 5) = 0;  // open to the south only
  c.starts = {{5, 5}};
  c.turns = TurnSet(2);
  const std::string p = test::validationError(c, pocket);
  EXPECT_NE(p.find("(a step turns -90, -45, 0, +45 or +90 deg)"), std::string::npos) << p;
  EXPECT_NE(p.find("[5, 4] is an obstacle, [4, 4] is an obstacle"), std::string::npos) << p;
  c.turns = TurnSet(4);
  EXPECT_EQ(test::validationError(c, pocket), "");  // a reversal to [6, 5]
}

TEST(PlannerStartPlacement, WithoutSeparationTheFleetStartsFromTheBaseCell) {
  const PlanningMap map = openMap(30, 30);
  auto distinctCells = [](const std::vector<geometry::Cell>& cells) {
    std::set<std::pair<int, int>> out;
    for (const geometry::Cell c : cells) out.insert({c.row, c.col});
    return out.size();
  };
  MissionConfig c = fastConfig(5);
  c.separation_m = 0.0;
  const MissionSetup setup = setUpMission(c, map, "m.yaml");
  EXPECT_EQ(distinctCells(setup.starts), 1U);
  EXPECT_EQ(setup.start_note, "");
  c.separation_m = 300.0;
  EXPECT_EQ(distinctCells(setUpMission(c, map, "m.yaml").starts), 5U);
  // Explicit starts may share a cell too, and only then.
  c.starts = {{5, 5}, {5, 5}, {9, 9}, {5, 5}, {9, 9}};
  EXPECT_NE(test::validationError(c, map).find("mission.separation_m"), std::string::npos);
  c.separation_m = 0.0;
  EXPECT_EQ(test::validationError(c, map), "");
}

TEST(PlannerStartPlacement, ExplicitStartFacingAnObstacleWallIsRefused) {
  PlanningMap map = openMap(10, 10);
  block(map, 4, 4, 0, 9);
  MissionConfig c = fastConfig(1);
  c.starts = {{5, 5}};
  const std::string e = test::validationError(c, map);
  EXPECT_NE(e.find("fleet.starts[0]"), std::string::npos) << e;
  EXPECT_NE(e.find("[4, 4] is an obstacle, [4, 5] is an obstacle, [4, 6] is an obstacle"),
            std::string::npos)
      << e;
  map.obstacle(4, 6) = 0;  // one free diagonal is enough
  EXPECT_EQ(test::validationError(c, map), "");
}

TEST(PlannerStartPlacement, AutomaticStartHasFreeCellsStraightAhead) {
  // The map centre lies inside a block; the nearest free cells south of it face the block.
  PlanningMap map = openMap(30, 30);
  block(map, 9, 15, 9, 18);
  MissionConfig c = fastConfig(1);
  const auto starts = setUpMission(c, map, "m.yaml").starts;
  ASSERT_EQ(starts.size(), 1U);
  EXPECT_GE(freeRunAhead(map, starts[0], c.start_heading), 3);
  const MissionResult r = planMission(map, c);
  EXPECT_FALSE(r.uavs[0].stopped_early);
  EXPECT_GT(r.uavs[0].track.size(), 10U);
  // The base is in the block: the CLI gets a note saying how far the UAV starts from it.
  const std::string note = setUpMission(c, map, "m.yaml").start_note;
  EXPECT_NE(note.find("map centre"), std::string::npos) << note;
  EXPECT_NE(note.find("obstacle"), std::string::npos) << note;
  EXPECT_NE(note.find(" km from it"), std::string::npos) << note;
}

TEST(PlannerStartPlacement, NoNoteWhenTheBaseIsFree) {
  const PlanningMap map = openMap(30, 30);
  EXPECT_EQ(setUpMission(fastConfig(4), map, "m.yaml").start_note, "");
  MissionConfig c = fastConfig(4);
  c.starts = {{5, 5}, {5, 10}, {10, 5}, {10, 10}};
  EXPECT_EQ(setUpMission(c, map, "m.yaml").start_note, "");
}

TEST(PlannerStartPlacement, NoteNamesBaseXyInANoFlyZone) {
  PlanningMap map = openMap(30, 30);
  block(map, 0, 12, 0, 12);
  MissionConfig c = fastConfig(3);
  c.bases = {geometry::cellCenter(map.prior.spec(), {4, 4})};
  const std::string note = setUpMission(c, map, "m.yaml").start_note;
  EXPECT_NE(note.find("'fleet.base_xy' [500900, 4005100]"), std::string::npos) << note;
  EXPECT_NE(note.find("obstacle"), std::string::npos) << note;
}

TEST(PlannerStartPlacement, StartsOnTheTopRowHeadingNorthAreNotChosen) {
  const PlanningMap map = openMap(20, 20);
  MissionConfig c = fastConfig(4);
  c.bases = {geometry::cellCenter(map.prior.spec(), {0, 10})};
  for (const geometry::Cell s : setUpMission(c, map, "m.yaml").starts) {
    EXPECT_GE(s.row, 3) << s.row << "," << s.col;
  }
  c.start_heading = 6;  // west: the top row is fine, the left edge is not
  c.bases = {geometry::cellCenter(map.prior.spec(), {10, 0})};
  for (const geometry::Cell s : setUpMission(c, map, "m.yaml").starts) {
    EXPECT_GE(s.col, 3) << s.row << "," << s.col;
  }
}

TEST(PlannerStartPlacement, PackedFleetBehindAWallTakesItsFirstSteps) {
  // 12 UAVs packed d_1 apart south of a block around the centre: without the free-run rule the
  // front row faced the block and every row behind was held by the row in front (13 of 20 never
  // moved).
  PlanningMap map = openMap(30, 30);
  block(map, 9, 15, 9, 18);
  for (const std::string kind : {"deroa", "greedy"}) {
    MissionConfig c = fastConfig(12);
    c.planner.kind = kind;
    const MissionResult r = planMission(map, c);
    for (const UavResult& u : r.uavs) {
      EXPECT_GT(u.track.size(), 1U) << kind << " UAV " << u.id;
    }
  }
}

TEST(PlannerStartPlacement, BoxedInLaterIsAllowed) {
  // A one-cell corridor two cells long: the start can take its first steps, then the UAV is
  // boxed in. That is a planning outcome (stopped_early), not an input error.
  PlanningMap map = openMap(10, 10);
  block(map, 0, 9, 0, 9);
  for (int r = 5; r <= 7; ++r) {
    map.obstacle(r, 5) = 0;
    map.prior(r, 5) = 0.3F;
  }
  MissionConfig c = fastConfig(1);
  c.starts = {{7, 5}};
  EXPECT_EQ(test::validationError(c, map), "");
  const MissionResult r = planMission(map, c);
  EXPECT_TRUE(r.uavs[0].stopped_early);
  EXPECT_EQ(r.uavs[0].track.size(), 3U);
}

TEST(PlannerStartPlacement, SeveralBasesEachSendTheirUavs) {
  const PlanningMap map = openMap(40, 40);
  const geometry::GridSpec& spec = map.prior.spec();
  MissionConfig c = fastConfig(8);
  c.bases = {geometry::cellCenter(spec, {8, 8}), geometry::cellCenter(spec, {30, 30})};
  const MissionSetup setup = setUpMission(c, map, "m.yaml");
  for (int i = 0; i < c.uav_count; ++i) {
    const Eigen::Vector2d base = c.bases[static_cast<std::size_t>(i % 2)];
    const Eigen::Vector2d other = c.bases[static_cast<std::size_t>(1 - i % 2)];
    const Eigen::Vector2d at =
        geometry::cellCenter(spec, setup.starts[static_cast<std::size_t>(i)]);
    EXPECT_LT((at - base).norm(), (at - other).norm()) << "UAV " << i + 1 << " not from its base";
  }
  EXPECT_EQ(setup.start_note, "");
  // bases: 4 — the centres of the map's quadrants.
  MissionConfig q = fastConfig(4);
  q.spread_bases = 4;
  const MissionSetup spread = setUpMission(q, map, "m.yaml");
  std::set<std::pair<int, int>> quadrants;
  for (const geometry::Cell s : spread.starts) quadrants.insert({s.row / 20, s.col / 20});
  EXPECT_EQ(quadrants.size(), 4U) << "one UAV per quadrant";
  const MissionConfig parsed = parseMissionConfig("fleet: {count: 4, bases: 4}\n", "m.yaml");
  EXPECT_EQ(parsed.spread_bases, 4);
  const MissionConfig listed =
      parseMissionConfig("fleet: {count: 2, bases: [[1, 2], [3, 4]]}\n", "m.yaml");
  ASSERT_EQ(listed.bases.size(), 2U);
  EXPECT_EQ(listed.bases[1], Eigen::Vector2d(3, 4));
  EXPECT_THROW(parseMissionConfig("fleet: {bases: 2, base_xy: [1, 2]}\n", "m.yaml"), InputError);
  EXPECT_THROW(parseMissionConfig("fleet: {bases: [[1]]}\n", "m.yaml"), InputError);
  EXPECT_THROW(parseMissionConfig("fleet: {bases: 0}\n", "m.yaml"), InputError);
}

}  // namespace
}  // namespace deroa::planner
