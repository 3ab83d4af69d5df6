// SPDX-License-Identifier: MIT
#include "deroa/planner/reward.hpp"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

/// Holds a path at its end points forever (the evaluator's convention), for pathMinDistance.
TimedPath held(const TimedPath& p) {
  TimedPath out;
  out.push_back({-1e12, p.front().x, p.front().y});
  out.insert(out.end(), p.begin(), p.end());
  out.push_back({1e12, p.back().x, p.back().y});
  return out;
}

/// Naive reference of RewardEvaluator::evaluate: full footprints and std::set instead of
/// leading edges and epoch stamps; pathMinDistance instead of the cursor walk.
RewardBreakdown naiveReward(const WorldModel& world, const FootprintTables& tables,
                            const RewardParams& rp, const Pose& start,
                            const std::vector<Turn>& plan, const std::vector<NeighbourPlan>& nbrs,
                            const std::vector<std::vector<Pose>>& planned_poses,
                            bool others_working) {
  const auto& spec = world.spec();
  auto cellsOf = [&](const Pose& p) {
    std::vector<int> out;
    for (const Offset o : tables.footprint(p.heading)) {
      const geometry::Cell c{p.cell.row + o.drow, p.cell.col + o.dcol};
      if (world.enterable(c)) {
        out.push_back(world.index(c));
      }
    }
    return out;
  };
  std::set<int> pre;
  for (int i : cellsOf(start)) {
    pre.insert(i);
  }
  for (const auto& poses : planned_poses) {
    for (const Pose& p : poses) {
      for (int i : cellsOf(p)) {
        pre.insert(i);
      }
    }
  }
  RewardBreakdown out;
  out.inside = world.prior(start.cell) > rp.threshold;
  std::set<int> seen;
  Pose pose = start;
  bool feasible = true;
  int connected = 0;
  for (Turn t : plan) {
    const Pose next = stepPose(pose, t, {spec.cell_size, rp.speed_mps, rp.step_time});
    if (next.time_s > rp.end_time_s) {
      break;
    }
    if (!world.enterable(next.cell)) {
      feasible = false;
      break;
    }
    const Eigen::Vector2d a = geometry::cellCenter(spec, pose.cell);
    const Eigen::Vector2d b = geometry::cellCenter(spec, next.cell);
    const TimedPath seg{{pose.time_s, a.x(), a.y()}, {next.time_s, b.x(), b.y()}};
    bool conn = false;
    for (const auto& n : nbrs) {
      const TimedPath h = held(n.path);
      if (pathMinDistance(seg, h) < rp.separation_m) {
        feasible = false;
      }
      conn = conn || (b - positionAt(h, next.time_s)).norm() <= rp.comm_range_m;
    }
    if (!feasible) {
      break;
    }
    connected += conn ? 1 : 0;
    out.turns += std::abs(t);
    for (int i : cellsOf(next)) {
      if (pre.count(i) || seen.count(i)) {
        continue;
      }
      seen.insert(i);
      const double p = world.probabilityAt(i);
      out.hc += std::min(1.0, p / rp.threshold);
      out.dc += world.looksAt(i) == 0 ? 1.0 : 0.0;
    }
    ++out.steps;
    pose = next;
  }
  out.feasible = feasible;
  out.feasible_steps = out.steps;
  out.s3 = 1.0 - static_cast<double>(out.turns) / (tables.turns().maxTurn() * rp.horizon);
  out.s4 = std::min(1.0, (out.hc + out.dc) / (2.0 * rp.horizon * tables.maxLeadingEdge()));
  out.s2 = nbrs.empty() ? (others_working ? 0.0 : 1.0)
                        : (out.steps > 0 ? static_cast<double>(connected) / out.steps : 1.0);
  const RewardWeights& w = out.inside ? rp.inside : rp.outside;
  out.value = feasible ? w.beta2 * out.s2 + w.beta3 * out.s3 + w.beta4 * out.s4
                       : -2.0 + static_cast<double>(out.feasible_steps) / rp.horizon;
  return out;
}

/// Mostly straight (60 %), the other turns of `turns` equally likely.
std::vector<Turn> randomPlan(Rng& rng, int L, const TurnSet& turns) {
  std::vector<Turn> p(static_cast<std::size_t>(L));
  for (auto& t : p) {
    const double u = uniform01(rng);
    t = u < 0.6 ? 0 : turns.begin()[1 + static_cast<int>((u - 0.6) / 0.4 * (turns.size() - 1))];
  }
  return p;
}

// Some looks already (300 random observations), so ΔC and p differ from the prior.
void lookAtRandomCells(WorldModel& world, Rng& rng) {
  for (int k = 0; k < 300; ++k) {
    const geometry::Cell c{uniformIndex(rng, world.rows()), uniformIndex(rng, world.cols())};
    if (world.enterable(c)) {
      world.observe(c, uniform01(rng) < 0.1);
    }
  }
}

/// Random calls and plans of `turns` on a random map, each evaluated fast and naively.
void checkAgainstNaiveReward(const TurnSet& turns, std::uint64_t seed) {
  SCOPED_TRACE("max turn " + std::to_string(turns.maxTurnDeg()) + " seed " + std::to_string(seed));
  PlanningMap map = test::randomMap(30, 34, seed, 4, 3);
  WorldModel world(map.prior, map.obstacle, {0.9, 0.05});
  Rng rng(seed * 77);
  lookAtRandomCells(world, rng);
  const double radius = seed % 2 == 0 ? 2500.0 : 1200.0;
  const FootprintTables tables(
      seed % 3 == 0 ? FootprintShape{3000, 1500} : FootprintShape{radius, radius}, 1000.0, turns);
  RewardParams rp;
  rp.horizon = 7;
  rp.separation_m = 2500.0;
  rp.comm_range_m = 6000.0;
  rp.end_time_s = 1e9;
  if (seed == 4) {
    rp.end_time_s = 200.0;  // truncation by the mission end
  }
  if (seed == 5) {
    rp.step_time = StepTime::Uniform;
  }
  RewardEvaluator ev(world, tables, rp);
  for (int call = 0; call < 20; ++call) {
    Pose start;
    do {
      start.cell = {uniformIndex(rng, 30), uniformIndex(rng, 34)};
    } while (!world.enterable(start.cell));
    start.heading = uniformIndex(rng, 8);
    start.time_s = 30.0 * uniform01(rng);
    std::vector<NeighbourPlan> nbrs(static_cast<std::size_t>(uniformIndex(rng, 4)));
    std::vector<std::vector<Pose>> planned(nbrs.size());
    for (std::size_t j = 0; j < nbrs.size(); ++j) {
      NeighbourPlan& n = nbrs[j];
      // Mostly close by (S1 live); sometimes far enough for only S2, or for the reward to
      // skip the neighbour's planned footprints.
      const int spread = uniform01(rng) < 0.7 ? 4 : 20;
      Pose p{{start.cell.row + uniformIndex(rng, 2 * spread + 1) - spread,
              start.cell.col + uniformIndex(rng, 2 * spread + 1) - spread},
             uniformIndex(rng, 8),
             start.time_s + 40.0 * uniform01(rng)};
      const auto xy = geometry::cellCenter(world.spec(), p.cell);
      n.path.push_back({p.time_s - 45.0, xy.x() + 500, xy.y()});
      n.path.push_back({p.time_s, xy.x(), xy.y()});
      for (int k = 0; k < 5; ++k) {
        p = stepPose(p, uniformIndex(rng, 3) - 1, {1000.0, rp.speed_mps});
        const auto q = geometry::cellCenter(world.spec(), p.cell);
        n.path.push_back({p.time_s, q.x(), q.y()});
        planned[j].push_back(p);
      }
      n.planned = std::make_shared<const PlannedFootprints>(
          plannedFootprints(planned[j], tables, world.spec(), nullptr));
    }
    std::vector<const NeighbourPlan*> ptrs;
    for (const auto& n : nbrs) {
      ptrs.push_back(&n);
    }
    const bool others = uniform01(rng) < 0.5;
    ev.begin(start, ptrs, others);
    for (int k = 0; k < 30; ++k) {
      const auto plan = randomPlan(rng, rp.horizon, turns);
      const RewardBreakdown fast = ev.evaluate(plan.data());
      const RewardBreakdown ref =
          naiveReward(world, tables, rp, start, plan, nbrs, planned, others);
      ASSERT_EQ(fast.feasible, ref.feasible) << "seed " << seed << " call " << call;
      ASSERT_EQ(fast.steps, ref.steps);
      ASSERT_EQ(fast.turns, ref.turns);
      ASSERT_NEAR(fast.hc, ref.hc, 1e-9);
      ASSERT_NEAR(fast.dc, ref.dc, 1e-9);
      ASSERT_NEAR(fast.s2, ref.s2, 1e-12);
      ASSERT_NEAR(fast.value, ref.value, 1e-9);
      if (fast.feasible) {
        ASSERT_GE(fast.value, 0.0);
        ASSERT_LE(fast.value, 1.0 + 1e-12);
      } else {
        ASSERT_LT(fast.value, -1.0);
      }
    }
  }
}

TEST(PlannerReward, FastPathEqualsNaiveReferenceOnRandomInputs) {
  for (const int m : {1, 2, 4}) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      checkAgainstNaiveReward(TurnSet(m), seed);
    }
  }
}

// The prefix memo changes nothing: plans that share their first turns (as DE's population
// does), scored with and without it, give the same breakdown to the last bit.
void checkPrefixMemo(const TurnSet& turns, std::uint64_t seed) {
  SCOPED_TRACE("max turn " + std::to_string(turns.maxTurnDeg()) + " seed " + std::to_string(seed));
  PlanningMap map = test::randomMap(30, 34, seed, 4, 3);
  WorldModel world(map.prior, map.obstacle, {0.9, 0.05});
  Rng rng(seed * 91);
  lookAtRandomCells(world, rng);
  const FootprintTables tables(FootprintShape{2500, 1500}, 1000.0, turns);
  RewardParams rp;
  rp.horizon = 8;
  rp.separation_m = 2500.0;
  rp.comm_range_m = 6000.0;
  rp.end_time_s = seed == 2 ? 250.0 : 1e9;
  RewardParams plain = rp;
  plain.memoize_prefixes = false;
  RewardEvaluator memo(world, tables, rp);
  RewardEvaluator reference(world, tables, plain);
  for (int call = 0; call < 15; ++call) {
    Pose start;
    do {
      start.cell = {uniformIndex(rng, 30), uniformIndex(rng, 34)};
    } while (!world.enterable(start.cell));
    start.heading = uniformIndex(rng, 8);
    NeighbourPlan n;
    const auto xy = geometry::cellCenter(world.spec(), start.cell);
    n.path = {{start.time_s, xy.x() + 3000.0, xy.y()},
              {start.time_s + 300.0, xy.x(), xy.y() + 3000.0}};
    const std::vector<const NeighbourPlan*> nbrs{&n};
    memo.begin(start, nbrs, true);
    reference.begin(start, nbrs, true);
    std::vector<std::vector<Turn>> plans{randomPlan(rng, rp.horizon, turns)};
    for (int k = 0; k < 200; ++k) {
      std::vector<Turn> p =
          plans[static_cast<std::size_t>(uniformIndex(rng, static_cast<int>(plans.size())))];
      const int from = uniformIndex(rng, rp.horizon);  // keep a prefix, redraw the rest
      for (int j = from; j < rp.horizon; ++j)
        p[static_cast<std::size_t>(j)] = turns.fromDigit(uniformIndex(rng, turns.size()));
      plans.push_back(p);
      const RewardBreakdown a = memo.evaluate(p.data());
      const RewardBreakdown b = reference.evaluate(p.data());
      ASSERT_EQ(a.feasible, b.feasible) << "seed " << seed << " call " << call << " plan " << k;
      ASSERT_EQ(a.feasible_steps, b.feasible_steps);
      ASSERT_EQ(a.steps, b.steps);
      ASSERT_EQ(a.turns, b.turns);
      ASSERT_EQ(a.hc, b.hc);
      ASSERT_EQ(a.dc, b.dc);
      ASSERT_EQ(a.s2, b.s2);
      ASSERT_EQ(a.s3, b.s3);
      ASSERT_EQ(a.s4, b.s4);
      ASSERT_EQ(a.value, b.value);
    }
  }
}

TEST(PlannerReward, PrefixMemoGivesBitIdenticalResults) {
  for (const int m : {1, 2, 4}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      checkPrefixMemo(TurnSet(m), seed);
    }
  }
}

TEST(PlannerReward, ObstacleAndEdgeMakeAPlanInfeasibleAndRankBelowFeasible) {
  PlanningMap map = test::randomMap(10, 10, 3);
  map.obstacle(3, 5) = 1;
  WorldModel world(map.prior, map.obstacle, {0.9, 0.05});
  test::StepEvaluator step(world);
  RewardEvaluator& ev = step.evaluator;
  ev.begin(Pose{{5, 5}, 0, 0.0}, {}, false);
  const std::vector<Turn> into_obstacle{0, 0, 0, 0};  // (4,5) then (3,5)
  const auto r1 = ev.evaluate(into_obstacle.data());
  EXPECT_FALSE(r1.feasible);
  EXPECT_EQ(r1.feasible_steps, 1);
  const std::vector<Turn> around{1, -1, 0, 0};  // (4,6), (3,6), (2,6), (1,6)
  const auto r2 = ev.evaluate(around.data());
  EXPECT_TRUE(r2.feasible);
  EXPECT_GT(r2.value, r1.value);
  ev.begin(Pose{{1, 1}, 7, 0.0}, {}, false);  // heading NW at the corner: off the map
  const auto r3 = ev.evaluate(into_obstacle.data());
  EXPECT_FALSE(r3.feasible);
  EXPECT_EQ(r3.feasible_steps, 1);
}

TEST(PlannerReward, SeparationViolationIsInfeasible) {
  PlanningMap map = test::randomMap(10, 10, 3);
  WorldModel world(map.prior, map.obstacle, {0.9, 0.05});
  const FootprintTables tables({500, 500}, 1000.0);
  RewardParams rp;
  rp.horizon = 3;
  rp.separation_m = 1500.0;
  rp.end_time_s = 1e9;
  RewardEvaluator ev(world, tables, rp);
  // A neighbour sitting at (2,5) the whole time; flying north from (5,5) reaches (3,5), 1 km.
  NeighbourPlan n;
  const auto xy = geometry::cellCenter(world.spec(), {2, 5});
  n.path = {{0.0, xy.x(), xy.y()}, {1000.0, xy.x(), xy.y()}};
  ev.begin(Pose{{5, 5}, 0, 0.0}, {&n}, true);
  const std::vector<Turn> north{0, 0, 0};
  const auto r = ev.evaluate(north.data());
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.feasible_steps, 1);         // (4,5) is 2 km away, (3,5) only 1 km
  const std::vector<Turn> away{1, 1, 1};  // NE, E, SE
  EXPECT_TRUE(ev.evaluate(away.data()).feasible);
}

}  // namespace
}  // namespace deroa::planner
