// SPDX-License-Identifier: MIT
// The IAMSAR search patterns (search_patterns.hpp, pattern_planner.hpp): each pattern's turn
// points against hand-computed ones, the track spacing S = W / C, the split among UAVs, and on
// random maps with obstacle boxes every track cell on the map and enterable.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "deroa/geometry/error.hpp"
#include "deroa/planner/mission_setup.hpp"
#include "deroa/planner/pattern_planner.hpp"
#include "deroa/planner/planner.hpp"
#include "deroa/planner/planner_registry.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

const std::vector<std::string> kPatterns = {"expanding-square", "sector", "creeping-line", "rings"};

PatternFrame frameAt(double row, double col, double spacing, int rows = 40, int cols = 40) {
  PatternFrame f;
  f.datum = {row, col};
  f.spacing = spacing;
  f.row_max = rows - 1;
  f.col_max = cols - 1;
  return f;
}

double legLength(GridPoint a, GridPoint b) {
  return std::hypot(b.row - a.row, b.col - a.col);
}

/// Bearing of the leg a → b [deg, clockwise from north, 0..360).
double bearingOf(GridPoint a, GridPoint b) {
  const double deg = std::atan2(b.col - a.col, -(b.row - a.row)) * 180.0 / M_PI;
  return deg < 0.0 ? deg + 360.0 : deg;
}

/// The turn from leg (a → b) to leg (b → c), right positive [deg, −180..180].
double turnAt(GridPoint a, GridPoint b, GridPoint c) {
  double d = bearingOf(b, c) - bearingOf(a, b);
  while (d > 180.0) d -= 360.0;
  while (d <= -180.0) d += 360.0;
  return d;
}

void expectPoint(GridPoint p, double row, double col, const std::string& what) {
  EXPECT_NEAR(p.row, row, 1e-9) << what;
  EXPECT_NEAR(p.col, col, 1e-9) << what;
}

/// A pattern planner built directly (as the DMPC loop does) on `map` for `cfg`.
struct Built {
  PlanningMap map;
  MissionConfig cfg;
  WorldModel world;
  FootprintTables tables;
  std::unique_ptr<TurnPlanner> planner;

  Built(PlanningMap m, MissionConfig c)
      : map(std::move(m)),
        cfg(std::move(c)),
        world(map.prior, map.obstacle, cfg.detection),
        tables(footprintShape(cfg), map.prior.spec().cell_size) {
    planner = plannerEntry(cfg.planner.kind).make(test::plannerSetup(map, world, tables, cfg));
  }
  const PatternPlanner& pattern() const { return dynamic_cast<const PatternPlanner&>(*planner); }
};

PlanningMap flatMap(int rows, int cols) {
  PlanningMap map = test::randomMap(rows, cols, 1, 0, 0);
  return map;
}

MissionConfig patternConfig(const std::string& kind, int uavs, const PlanningMap& map,
                            geometry::Cell datum) {
  MissionConfig c = test::smallConfig(uavs, 3);
  c.planner.kind = kind;
  c.sensor_radius_m = 1500.0;  // W = 3 km = 3 cells
  c.planner.pattern.datum_xy = geometry::cellCenter(map.prior.spec(), datum);
  return c;
}

// --- geometry against hand-computed cases ---------------------------------------------------

TEST(PlannerPatterns, ExpandingSquareLegsAreSSTwoSTwoSThreeSWithRightTurns) {
  const PatternPath p = expandingSquare(frameAt(20, 20, 3.0));
  ASSERT_GE(p.size(), 9U);
  expectPoint(p[0], 20, 20, "datum");
  expectPoint(p[1], 17, 20, "3 north");
  expectPoint(p[2], 17, 23, "3 east");
  expectPoint(p[3], 23, 23, "6 south");
  expectPoint(p[4], 23, 17, "6 west");
  expectPoint(p[5], 14, 17, "9 north");
  expectPoint(p[6], 14, 26, "9 east");
  expectPoint(p[7], 26, 26, "12 south");
  for (std::size_t k = 1; k < p.size(); ++k) {
    EXPECT_NEAR(legLength(p[k - 1], p[k]), 3.0 * static_cast<double>((k + 1) / 2), 1e-9)
        << "leg " << k;
    if (k + 1 < p.size()) {
      EXPECT_NEAR(turnAt(p[k - 1], p[k], p[k + 1]), 90.0, 1e-9);
    }
  }
  // It grows until it covers the 40 x 40 area, corners included: its last full ring lies beyond
  // the edge 20.5 cells from the datum.
  double lo = 20.0;
  double hi = 20.0;
  for (const GridPoint& q : p) {
    lo = std::min({lo, q.row, q.col});
    hi = std::max({hi, q.row, q.col});
  }
  EXPECT_LE(lo, -0.5);
  EXPECT_GE(hi, 39.5);
}

TEST(PlannerPatterns, InterleavedSpiralsTogetherFlyTheSingleSpiralsTracks) {
  const PatternFrame f = frameAt(20, 20, 2.0);
  const PatternPath a = expandingSquare(f, 1, 2);
  const PatternPath b = expandingSquare(f, 2, 2);
  const std::vector<double> a_legs{2, 2, 4, 4, 8, 8, 12, 12};  // a = S, d = 2S
  const std::vector<double> b_legs{4, 4, 8, 8, 12, 12, 16};    // a = d = 2S
  ASSERT_GT(a.size(), a_legs.size());
  ASSERT_GT(b.size(), b_legs.size());
  for (std::size_t k = 0; k < a_legs.size(); ++k) {
    EXPECT_NEAR(legLength(a[k], a[k + 1]), a_legs[k], 1e-9) << "UAV 1 leg " << k;
  }
  for (std::size_t k = 0; k < b_legs.size(); ++k) {
    EXPECT_NEAR(legLength(b[k], b[k + 1]), b_legs[k], 1e-9) << "UAV 2 leg " << k;
  }
  // The north tracks (legs 1, 5, 9, … flown east) lie S, 3S, 5S out for UAV 1, 2S, 4S for 2.
  EXPECT_NEAR(a[1].row, 18, 1e-9);
  EXPECT_NEAR(a[5].row, 14, 1e-9);
  EXPECT_NEAR(b[1].row, 16, 1e-9);
  EXPECT_NEAR(b[5].row, 12, 1e-9);
}

TEST(PlannerPatterns, SectorSearchIsThreeTrianglesOfRadialsSixtyDegreesApart) {
  PatternFrame f = frameAt(20, 20, 2.0);
  f.radius = 6.0;
  std::vector<PatternPath> t = sectorTriangles(f, 3);
  ASSERT_EQ(t.size(), 3U);
  PatternPath p;
  for (const PatternPath& tri : t) {
    for (const GridPoint& q : tri) {
      if (p.empty() || legLength(p.back(), q) > 1e-9) p.push_back(q);
    }
  }
  ASSERT_EQ(p.size(), 10U);  // datum, 2 corners, datum, 2, datum, 2, datum
  const double h = 6.0 * std::sqrt(3.0) / 2.0;
  expectPoint(p[1], 14, 20, "R north");
  expectPoint(p[2], 17, 20 + h, "R at 60");
  expectPoint(p[3], 20, 20, "datum");
  expectPoint(p[4], 23, 20 - h, "R at 240: straight on through the datum");
  expectPoint(p[5], 17, 20 - h, "R at 300");
  expectPoint(p[7], 23, 20 + h, "R at 120");
  expectPoint(p[8], 26, 20, "R at 180");
  expectPoint(p[9], 20, 20, "datum");
  for (std::size_t k = 1; k < p.size(); ++k) {
    EXPECT_NEAR(legLength(p[k - 1], p[k]), 6.0, 1e-9) << "leg " << k;
  }
  // 120° right at every corner; straight on through the datum.
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    const bool datum = k % 3 == 0;
    EXPECT_NEAR(turnAt(p[k - 1], p[k], p[k + 1]), datum ? 0.0 : 120.0, 1e-9) << "point " << k;
  }
  // The repeat is turned by half the 60° between radials.
  const PatternPath r = sectorTriangles(f, 3, 30.0)[0];
  EXPECT_NEAR(bearingOf(r[0], r[1]), 30.0, 1e-9);
}

TEST(PlannerPatterns, CreepingLineLegsAreParallelSApartWithTurnPointsAtTheEdge) {
  // 30 rows x 20 columns: legs along the longer side (north-south), S = 4.
  PatternFrame f = frameAt(15, 10, 4.0, 30, 20);
  const std::vector<PatternPath> legs = creepingLineLegs(f);
  ASSERT_EQ(legs.size(), 5U);  // cols 1.5, 5.5, 9.5, 13.5, 17.5 (S/2 in from −0.5)
  for (std::size_t j = 0; j < legs.size(); ++j) {
    const PatternPath& l = legs[j];
    EXPECT_NEAR(l[0].col, 1.5 + 4.0 * static_cast<double>(j), 1e-9);
    EXPECT_NEAR(l[1].col, l[0].col, 1e-9) << "parallel to the columns";
    // Turn points S/2 inside the edge rows −0.5 and 29.5, alternating north and south.
    EXPECT_NEAR(l[0].row, j % 2 == 0 ? 27.5 : 1.5, 1e-9);
    EXPECT_NEAR(l[1].row, j % 2 == 0 ? 1.5 : 27.5, 1e-9);
  }
  // Rotated by 45°: still parallel and S apart across the track.
  f.orientation_deg = 45.0;
  const std::vector<PatternPath> rotated = creepingLineLegs(f);
  ASSERT_GE(rotated.size(), 3U);
  const GridPoint across = bearingStep(135.0);
  for (std::size_t j = 0; j < rotated.size(); ++j) {
    const double bearing = bearingOf(rotated[j][0], rotated[j][1]);
    EXPECT_NEAR(std::fmod(bearing + 360.0, 180.0), 45.0, 1e-6) << "leg " << j;
    if (j > 0) {
      const GridPoint a = rotated[j - 1][0];
      const GridPoint b = rotated[j][0];
      EXPECT_NEAR((b.row - a.row) * across.row + (b.col - a.col) * across.col, 4.0, 1e-9);
    }
  }
}

TEST(PlannerPatterns, RingsHaveRadiiSTwoSAndStartOnTheOrientation) {
  const std::vector<PatternPath> rings = ringLoops(frameAt(20, 20, 3.0));
  ASSERT_GE(rings.size(), 9U);  // out to the farthest corner, √2·20.5 ≈ 29 cells
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const double r = 3.0 * static_cast<double>(k + 1);
    for (const GridPoint& q : rings[k]) {
      EXPECT_NEAR(std::hypot(q.row - 20.0, q.col - 20.0), r, 1e-9);
    }
    expectPoint(rings[k].front(), 20.0 - r, 20.0, "north first");
    expectPoint(rings[k].back(), 20.0 - r, 20.0, "closed");
    const double chord = 180.0 / static_cast<double>(rings[k].size() - 1);  // half the step
    EXPECT_NEAR(bearingOf(rings[k][0], rings[k][1]), 90.0 + chord, 1e-9) << "clockwise";
  }
}

TEST(PlannerPatterns, RasterizedLegsAreEightConnected) {
  const std::vector<geometry::Cell> cells = rasterizePath({{0, 0}, {3, 7}, {10, 2}});
  EXPECT_EQ(cells.front(), (geometry::Cell{0, 0}));
  EXPECT_EQ(cells.back(), (geometry::Cell{10, 2}));
  for (std::size_t k = 1; k < cells.size(); ++k) {
    EXPECT_EQ(chebyshevCells(cells[k - 1], cells[k]), 1) << k;
  }
}

// --- spacing --------------------------------------------------------------------------------

TEST(PlannerPatterns, TrackSpacingIsSweepWidthOverCoverageFactorUnlessGiven) {
  PatternSettings p;
  EXPECT_DOUBLE_EQ(trackSpacingM(p, 3000.0), 3000.0);
  p.coverage_factor = 1.5;
  EXPECT_DOUBLE_EQ(trackSpacingM(p, 3000.0), 2000.0);
  p.spacing_m = 5000.0;
  EXPECT_DOUBLE_EQ(trackSpacingM(p, 3000.0), 5000.0);
  EXPECT_DOUBLE_EQ(sweepWidthM(1500.0, 1000.0), 3000.0);
  EXPECT_DOUBLE_EQ(sweepWidthM(100.0, 1000.0), 1000.0);  // at least the cell below

  const PlanningMap map = flatMap(30, 30);
  MissionConfig c = patternConfig("expanding-square", 1, map, {15, 15});
  EXPECT_DOUBLE_EQ(Built(map, c).pattern().frame().spacing, 3.0);  // 2·1500 m / 1 km cells
  c.planner.pattern.coverage_factor = 1.5;
  EXPECT_DOUBLE_EQ(Built(map, c).pattern().frame().spacing, 2.0);
  c.planner.pattern.spacing_m = 5000.0;
  EXPECT_DOUBLE_EQ(Built(map, c).pattern().frame().spacing, 5.0);
}

TEST(PlannerPatterns, PlannerLaysTheSquareOutFromTheDatumCell) {
  const PlanningMap map = flatMap(30, 30);
  const Built b(map, patternConfig("expanding-square", 1, map, {12, 17}));
  const std::vector<geometry::Cell>& track = b.pattern().track(0);
  const std::vector<geometry::Cell> first{{12, 17}, {11, 17}, {10, 17}, {9, 17},
                                          {9, 18},  {9, 19},  {9, 20},  {10, 20}};
  ASSERT_GE(track.size(), first.size());
  for (std::size_t k = 0; k < first.size(); ++k) EXPECT_EQ(track[k], first[k]) << k;
}

TEST(PlannerPatterns, DefaultDatumIsTheProbabilityWeightedCentroid) {
  PlanningMap map = flatMap(20, 30);
  for (int r = 0; r < 20; ++r) {
    for (int c = 0; c < 30; ++c) map.prior(r, c) = 0.0F;
  }
  map.prior(4, 6) = 0.5F;
  map.prior(4, 10) = 0.5F;
  WorldModel world(map.prior, map.obstacle, DetectionModel{});
  EXPECT_EQ(patternDatumCell({}, map.prior, world), (geometry::Cell{4, 8}));
  map.obstacle(4, 8) = 1;  // the centroid in an obstacle: its nearest enterable cell
  WorldModel blocked(map.prior, map.obstacle, DetectionModel{});
  EXPECT_EQ(patternDatumCell({}, map.prior, blocked), (geometry::Cell{3, 8}));  // row first
}

// --- properties on random maps --------------------------------------------------------------

TEST(PlannerPatterns, EveryTrackCellIsOnTheMapEnterableForOneToFiveUavs) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const PlanningMap map = test::randomMap(26, 31, seed, 3, 5);
    for (const std::string& kind : kPatterns) {
      for (int n = 1; n <= 5; ++n) {
        MissionConfig c = test::smallConfig(n, seed);
        c.planner.kind = kind;
        c.sensor_radius_m = 1000.0 + 500.0 * static_cast<double>(seed % 3);
        c.planner.pattern.orientation_deg = 30.0 * static_cast<double>(seed);
        SCOPED_TRACE(kind + " seed " + std::to_string(seed) + " UAVs " + std::to_string(n));
        const Built b(map, c);
        std::size_t cells = 0;
        for (int u = 0; u < n; ++u) {
          for (int pass = 0; pass < 2; ++pass) {
            for (const geometry::Cell cell : b.pattern().track(u, pass)) {
              ASSERT_TRUE(map.prior.spec().contains(cell));
              ASSERT_EQ(map.obstacle(cell), 0);
              ++cells;
            }
          }
        }
        EXPECT_GT(cells, 0U);
      }
    }
  }
}

std::set<std::pair<int, int>> cellSet(const std::vector<geometry::Cell>& cells) {
  std::set<std::pair<int, int>> s;
  for (const geometry::Cell c : cells) s.insert({c.row, c.col});
  return s;
}

TEST(PlannerPatterns, TeamsSplitThePatternIntoDistinctPartsThatCoverIt) {
  const PlanningMap map = flatMap(30, 36);
  for (const std::string& kind : kPatterns) {
    const auto single =
        cellSet(Built(map, patternConfig(kind, 1, map, {14, 17})).pattern().track(0));
    for (int n = 2; n <= 5; ++n) {
      SCOPED_TRACE(kind + " UAVs " + std::to_string(n));
      const Built team(map, patternConfig(kind, n, map, {14, 17}));
      std::set<std::pair<int, int>> all;
      std::size_t summed = 0;
      for (int u = 0; u < n; ++u) {
        const auto mine = cellSet(team.pattern().track(u));
        EXPECT_FALSE(mine.empty()) << "UAV " << u + 1 << " has no part";
        summed += mine.size();
        all.insert(mine.begin(), mine.end());
      }
      // Distinct: parts overlap only where tracks cross.
      EXPECT_GT(static_cast<double>(all.size()), 0.7 * static_cast<double>(summed));
      // Covering: every cell of the single pattern is flown by the team or lies within one
      // track spacing of a cell it flies (the joints between parts, the interleaved spirals'
      // corners).
      std::size_t missed = 0;
      for (const auto& [r, c] : single) {
        bool near = false;
        for (int dr = -3; dr <= 3 && !near; ++dr) {
          for (int dc = -3; dc <= 3 && !near; ++dc) near = all.count({r + dr, c + dc}) > 0;
        }
        missed += near ? 0 : 1;
      }
      EXPECT_EQ(missed, 0U);
      if (kind == "rings" || (kind == "sector" && n <= 3)) {
        // The same pieces shared out: nothing beyond the single pattern's cells. (A creeping
        // line's block may be flown from its other end, joining its legs at the other edge.)
        for (const auto& cell : all)
          EXPECT_EQ(single.count(cell), 1U) << cell.first << "," << cell.second;
      }
    }
  }
}

TEST(PlannerPatterns, CreepingLineGivesEachUavAContiguousBlockOfLegs) {
  const PlanningMap map = flatMap(30, 36);
  MissionConfig c = patternConfig("creeping-line", 3, map, {14, 17});
  c.planner.pattern.orientation_deg = 0.0;  // legs north-south: blocks of columns
  const Built b(map, c);
  std::vector<std::pair<int, int>> ranges;
  for (int u = 0; u < 3; ++u) {
    int lo = 1000;
    int hi = -1;
    for (const geometry::Cell cell : b.pattern().track(u)) {
      lo = std::min(lo, cell.col);
      hi = std::max(hi, cell.col);
    }
    ranges.push_back({lo, hi});
  }
  std::sort(ranges.begin(), ranges.end());
  EXPECT_LT(ranges[0].second, ranges[1].first);
  EXPECT_LT(ranges[1].second, ranges[2].first);
}

TEST(PlannerPatterns, SteeringLooksAUTurnAheadPastAnObstacleOnTheInnerSide) {
  // Flying west along row 5 just past the goal (6, 12), a box south of the row: every single
  // 45° turn leads farther from the goal (the left one is blocked), so one step ahead keeps
  // flying west; four steps ahead see that turning right (north) gets round.
  PlanningMap map = test::randomMap(12, 20, 1, 0, 0);
  for (int r = 6; r <= 8; ++r) {
    for (int c = 4; c <= 11; ++c) map.obstacle(r, c) = 1;
  }
  WorldModel world(map.prior, map.obstacle, {0.9, 0.05});
  test::StepEvaluator step(world);
  RewardEvaluator& ev = step.evaluator;
  const Pose pose{{5, 10}, 6, 0.0};  // heading west
  ev.begin(pose, {}, false);
  DistanceFields fields(world, 4);
  const geometry::Cell goal{6, 12};
  const TurnSet turns;
  const StepTiming timing;
  EXPECT_EQ(steerTowards(ev, pose, goal, &fields.to(goal), turns, timing, 20, 1), 0);
  EXPECT_EQ(steerTowards(ev, pose, goal, &fields.to(goal), turns, timing, 20, 4), 1);
}

// --- flown in the DMPC loop -----------------------------------------------------------------

/// `u` passes within one cell of the first `count` turn points of `path` (after its start), in
/// their order.
void expectTurnPointsFlown(const UavResult& u, const PatternPath& path, std::size_t count) {
  ASSERT_GT(path.size(), count);
  std::size_t at = 0;
  for (std::size_t k = 1; k <= count; ++k) {
    const geometry::Cell corner{static_cast<int>(std::lround(path[k].row)),
                                static_cast<int>(std::lround(path[k].col))};
    while (at < u.track.size() && chebyshevCells(u.track[at].cell, corner) > 1) ++at;
    ASSERT_LT(at, u.track.size()) << "turn point " << k << " not reached";
  }
}

TEST(PlannerPatterns, FlownSquareVisitsItsTurnPointsInOrder) {
  const PlanningMap map = flatMap(30, 30);
  MissionConfig c = patternConfig("expanding-square", 1, map, {15, 15});
  c.starts = {{15, 15}};
  c.duration_s = 90.0 * 60.0;
  c.turns = TurnSet(2);  // 90° per step: the square's corners can be flown
  const MissionResult r = planMission(map, c);
  expectTurnPointsFlown(r.uavs[0], Built(map, c).pattern().path(0), 8);
}

TEST(PlannerPatterns, SameSeedSameTracksForEveryPattern) {
  const PlanningMap map = test::randomMap(28, 28, 4, 4, 3);
  for (const std::string& kind : kPatterns) {
    MissionConfig c = test::smallConfig(3, 21);
    c.planner.kind = kind;
    EXPECT_EQ(test::missionJsonOf(planMission(map, c)).dump(),
              test::missionJsonOf(planMission(map, c)).dump())
        << kind;
  }
}

TEST(PlannerPatterns, OneGroupFliesASpiralWhileTheOtherPlans) {
  const PlanningMap map = flatMap(36, 36);
  MissionConfig c = test::smallConfig(1, 4);
  c.uav_count = 3;
  c.planner.pattern.datum_xy = geometry::cellCenter(map.prior.spec(), {18, 18});
  VehicleGroup spiral;
  spiral.name = "spiral";
  spiral.count = 1;
  spiral.sensor_radius_m = 1500.0;
  spiral.turns = TurnSet(2);
  spiral.planner = "expanding-square";
  spiral.bases = {geometry::cellCenter(map.prior.spec(), {18, 18})};
  VehicleGroup planned = spiral;
  planned.name = "planned";
  planned.count = 2;
  planned.planner.reset();  // the mission's planner.kind: deroa
  planned.bases = {geometry::cellCenter(map.prior.spec(), {5, 5})};
  c.groups = {spiral, planned};
  const MissionResult r = planMission(map, c);
  EXPECT_GT(r.metrics.timing.reward_evaluations, 0);  // group B plans with DE
  const nlohmann::json groups = test::missionJsonOf(r)["scenario"]["groups"];
  EXPECT_EQ(groups[0].value("planner", ""), "expanding-square");
  EXPECT_FALSE(groups[1].contains("planner"));

  // Group A's UAV flies the spiral it would fly alone.
  MissionConfig alone = c;
  alone.groups.clear();
  alone.uav_count = 1;
  alone.planner.kind = "expanding-square";
  alone.sensor_radius_m = 1500.0;
  alone.turns = TurnSet(2);
  alone.starts = {r.uavs[0].track.front().cell};
  expectTurnPointsFlown(r.uavs[0], Built(map, alone).pattern().path(0), 6);
  // Group B's UAVs do not: their first minutes are not a square spiral around the datum.
  for (int u = 1; u < 3; ++u) {
    EXPECT_GT(chebyshevCells(r.uavs[static_cast<std::size_t>(u)].track[5].cell, {18, 18}), 3);
  }
}

// --- configuration --------------------------------------------------------------------------

TEST(PlannerPatterns, PatternKeysParseAndBadValuesNameTheirKey) {
  const MissionConfig c = parseMissionConfig(
      "planner: {kind: sector, pattern: {datum_xy: [500500, 4010500], spacing_m: 2000, "
      "coverage_factor: 0.8, orientation_deg: 45, radius_m: 9000}}\n",
      "t.yaml");
  EXPECT_EQ(c.planner.kind, "sector");
  EXPECT_DOUBLE_EQ(c.planner.pattern.datum_xy->x(), 500500.0);
  EXPECT_DOUBLE_EQ(*c.planner.pattern.spacing_m, 2000.0);
  EXPECT_DOUBLE_EQ(c.planner.pattern.coverage_factor, 0.8);
  EXPECT_DOUBLE_EQ(*c.planner.pattern.orientation_deg, 45.0);
  EXPECT_DOUBLE_EQ(*c.planner.pattern.radius_m, 9000.0);
  const auto message = [](const std::string& yaml) {
    try {
      parseMissionConfig(yaml, "t.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("planner: {pattern: {spacing_m: 0}}\n").find("planner.pattern.spacing_m"),
            std::string::npos);
  EXPECT_NE(message("planner: {pattern: {coverage_factor: -1}}\n")
                .find("planner.pattern.coverage_factor"),
            std::string::npos);
  EXPECT_NE(message("planner: {pattern: {radius_m: 0}}\n").find("planner.pattern.radius_m"),
            std::string::npos);
  EXPECT_NE(message("planner: {pattern: {datum_xy: [1, 2], datum_lat_lon: [42, 1]}}\n")
                .find("datum_lat_lon"),
            std::string::npos);
  EXPECT_NE(message("planner: {pattern: {leg_m: 3}}\n").find("leg_m"), std::string::npos);
  EXPECT_NE(message("fleet: {groups: [{count: 1, planner: zigzag}]}\n").find("planner"),
            std::string::npos);
  EXPECT_EQ(parseMissionConfig("fleet: {groups: [{count: 1, planner: rings}]}\n", "t.yaml")
                .groups[0]
                .planner.value_or(""),
            "rings");
}

TEST(PlannerPatterns, DatumOffTheMapOrInAnObstacleIsRefused) {
  PlanningMap map = flatMap(20, 20);
  map.obstacle(5, 5) = 1;
  MissionConfig c = test::smallConfig(1, 1);
  c.planner.kind = "rings";
  c.planner.pattern.datum_xy = Eigen::Vector2d(100.0, 100.0);
  std::string e = test::validationError(c, map);
  EXPECT_NE(e.find("planner.pattern.datum_xy"), std::string::npos) << e;
  EXPECT_NE(e.find("off the map"), std::string::npos) << e;
  c.planner.pattern.datum_xy = geometry::cellCenter(map.prior.spec(), {5, 5});
  e = test::validationError(c, map);
  EXPECT_NE(e.find("planner.pattern.datum_xy"), std::string::npos) << e;
  EXPECT_NE(e.find("obstacle"), std::string::npos) << e;
  c.planner.pattern.datum_xy = geometry::cellCenter(map.prior.spec(), {6, 5});
  EXPECT_EQ(test::validationError(c, map), "");
}

}  // namespace
}  // namespace deroa::planner
