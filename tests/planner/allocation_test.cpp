// SPDX-License-Identifier: MIT
// The cooperative allocation: every cell of value that the fleet can reach belongs to exactly one
// working UAV's share, the shares balance, a lost UAV's share goes to the others, no UAV is given
// a share out of its reach, the pull leads into the share, and all of it is seeded.
#include "deroa/planner/allocation.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "deroa/planner/planner.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

struct Scene {
  PlanningMap map = test::randomMap(60, 70, 5, 6, 3);
  WorldModel world{map.prior, map.obstacle, DetectionModel{}};
  geometry::GridSpec spec = map.prior.spec();
};

std::vector<AllocatedUav> fleetAt(const geometry::GridSpec& spec,
                                  const std::vector<geometry::Cell>& cells, double range_m) {
  std::vector<AllocatedUav> out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    out.push_back({static_cast<int>(i), geometry::cellCenter(spec, cells[i]), range_m});
  }
  return out;
}

/// Owner of every enterable cell, by a naive walk.
std::map<int, int> cellsPerOwner(const Scene& s, SearchAllocation& a) {
  std::map<int, int> count;
  for (int r = 0; r < s.spec.rows; ++r) {
    for (int c = 0; c < s.spec.cols; ++c) {
      if (s.world.enterable({r, c})) ++count[a.owner({r, c})];
    }
  }
  return count;
}

TEST(Allocation, EveryCellOfValueInReachHasOneWorkingOwnerAndTheSharesBalance) {
  Scene s;
  SearchAllocation a(s.world, {}, 8, 7);
  const auto fleet = fleetAt(s.spec, {{30, 35}, {31, 35}, {30, 36}, {32, 34}, {29, 33}}, 1e9);
  a.allocate(fleet, false);
  const auto count = cellsPerOwner(s, a);
  EXPECT_EQ(count.count(-1), 0U) << "unowned cells although every cell has value and is in reach";
  std::vector<double> values;
  for (const AllocatedUav& u : fleet) {
    EXPECT_GT(count.count(u.index), 0U) << "UAV " << u.index << " got no share";
    values.push_back(a.shareValue(u.index));
  }
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  EXPECT_LT(*hi / *lo, 1.3) << "shares of very different value";
}

TEST(Allocation, ALostUavsShareGoesToTheOthers) {
  Scene s;
  SearchAllocation a(s.world, {}, 8, 3);
  auto fleet = fleetAt(s.spec, {{10, 10}, {10, 60}, {50, 10}, {50, 60}}, 1e9);
  a.allocate(fleet, false);
  std::set<std::pair<int, int>> lost_cells;
  for (int r = 0; r < s.spec.rows; ++r) {
    for (int c = 0; c < s.spec.cols; ++c) {
      if (a.owner({r, c}) == 2) lost_cells.insert({r, c});
    }
  }
  ASSERT_FALSE(lost_cells.empty());
  fleet.erase(fleet.begin() + 2);
  a.allocate(fleet, false);
  EXPECT_EQ(a.shareValue(2), 0.0);
  for (const auto& [r, c] : lost_cells) {
    const int owner = a.owner({r, c});
    EXPECT_TRUE(owner == 0 || owner == 1 || owner == 3)
        << "cell " << r << "," << c << ": " << owner;
  }
}

TEST(Allocation, NoUavIsGivenAShareOutOfItsReach) {
  Scene s;
  SearchAllocation a(s.world, {}, 8, 11);
  // Two UAVs at opposite corners that can fly 25 km: each can reach only its own corner.
  const auto fleet = fleetAt(s.spec, {{2, 2}, {57, 67}}, 25000.0);
  a.allocate(fleet, false);
  for (int r = 0; r < s.spec.rows; ++r) {
    for (int c = 0; c < s.spec.cols; ++c) {
      const int owner = a.owner({r, c});
      if (owner < 0) continue;
      const double d = (geometry::cellCenter(s.spec, {r, c}) - fleet[owner].xy).norm();
      EXPECT_LE(d, 25000.0 + 3000.0) << "cell " << r << "," << c << " given to UAV " << owner;
    }
  }
  EXPECT_EQ(a.owner({30, 35}), -1) << "the middle is out of everyone's reach";
}

TEST(Allocation, ThePullLeadsIntoTheShareAndTheSameSeedGivesTheSameShares) {
  Scene s;
  const auto fleet = fleetAt(s.spec, {{30, 35}, {30, 37}, {32, 35}}, 1e9);
  SearchAllocation a(s.world, {}, 8, 5);
  SearchAllocation b(s.world, {}, 8, 5);
  a.allocate(fleet, false);
  b.allocate(fleet, false);
  for (int r = 0; r < s.spec.rows; r += 3) {
    for (int c = 0; c < s.spec.cols; c += 3) EXPECT_EQ(a.owner({r, c}), b.owner({r, c}));
  }
  // Far from its share, the pull grows toward it.
  for (int k = 0; k < 3; ++k) {
    double best = -1.0;
    geometry::Cell at{0, 0};
    for (int r = 0; r < s.spec.rows; ++r) {
      for (int c = 0; c < s.spec.cols; ++c) {
        if (a.owner({r, c}) == k && a.attraction(k, {r, c}) > best) {
          best = a.attraction(k, {r, c});
          at = {r, c};
        }
      }
    }
    EXPECT_GT(best, 0.0);
    const geometry::Cell corner{at.row < 30 ? 59 : 0, at.col < 35 ? 69 : 0};
    EXPECT_LT(a.attraction(k, corner), best) << "UAV " << k;
  }
}

TEST(Allocation, PlanningWithSharesSpreadsAPackedFleet) {
  // A fleet packed at the centre of an open map: with shares the UAVs end far apart.
  PlanningMap map = test::randomMap(60, 60, 9, 6, 0);
  MissionConfig cfg = test::smallConfig(6, 4);
  cfg.duration_s = 90 * 60.0;
  cfg.planner.kind = "deroa";
  const MissionResult cooperative = planMission(map, cfg);
  cfg.planner.kind = "deroa-paper";
  const MissionResult paper = planMission(map, cfg);
  EXPECT_GT(cooperative.metrics.coverage, paper.metrics.coverage);
}

}  // namespace
}  // namespace deroa::planner
