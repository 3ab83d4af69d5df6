// SPDX-License-Identifier: MIT
#include "deroa/planner/de_optimizer.hpp"

#include <set>

#include <gtest/gtest.h>

#include "deroa/planner/reward.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

/// All |turns|^L plans, the best value and how many plans reach it.
std::pair<double, int> bruteForce(RewardEvaluator& ev, int L, std::vector<Turn>* argmax,
                                  const TurnSet& turns = TurnSet()) {
  int total = 1;
  for (int i = 0; i < L; ++i) {
    total *= turns.size();
  }
  double best = -1e300;
  int count = 0;
  std::vector<Turn> plan(static_cast<std::size_t>(L));
  for (int code = 0; code < total; ++code) {
    int c = code;
    for (int j = L - 1; j >= 0; --j) {
      plan[static_cast<std::size_t>(j)] = turns.fromDigit(c % turns.size());
      c /= turns.size();
    }
    const double v = ev.value(plan.data());
    if (v > best + 1e-12) {
      best = v;
      count = 1;
      if (argmax) {
        *argmax = plan;
      }
    } else if (std::abs(v - best) <= 1e-12) {
      ++count;
    }
  }
  return {best, count};
}

// A single straight corridor of high probability running north-east from the cell ahead-right
// of a UAV heading north; everything else p = 0. The unique optimum turns right once and
// flies straight down the corridor: [+1, 0, 0, 0, 0, 0].
TEST(PlannerDe, FindsTheKnownOptimumOfAStraightCorridor) {
  const int L = 6;
  PlanningMap map;
  const auto spec = test::makeSpec(20, 20);
  map.prior = geometry::Raster<float>(spec, 0.0F);
  map.obstacle = geometry::Raster<std::uint8_t>(spec, 0);
  for (int k = 1; k <= L + 2; ++k) {
    map.prior(10 - k, 5 + k) = 0.9F;
  }
  WorldModel world(map.prior, map.obstacle, {0.9, 0.05});
  const FootprintTables tables({0.0, 0.0}, spec.cell_size);  // footprint = the cell below
  RewardParams rp;
  rp.horizon = L;
  rp.end_time_s = 1e9;
  RewardEvaluator ev(world, tables, rp);
  ev.begin(Pose{{10, 5}, 0, 0.0}, {}, false);

  std::vector<Turn> argmax;
  const auto [best, count] = bruteForce(ev, L, &argmax);
  ASSERT_EQ(count, 1);
  const std::vector<Turn> expected{1, 0, 0, 0, 0, 0};
  ASSERT_EQ(argmax, expected);
  // By hand: S2 = 1 (alone), S3 = 1 − 1/6, S4 = (6 + 6)/(2·6·1) = 1, outside weights.
  EXPECT_NEAR(best, 0.2 * 1.0 + 0.1 * (5.0 / 6.0) + 0.7 * 1.0, 1e-12);

  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    DeOptimizer de(L, {12, 30, 0.8, 0.7, 0.1});
    Rng rng(seed);
    const std::vector<std::vector<Turn>> seeds{std::vector<Turn>(L, 0)};
    const DeResult r = de.optimize(seeds, rng, [&](const Turn* x) { return ev.value(x); });
    EXPECT_EQ(r.best, expected) << "seed " << seed;
    EXPECT_NEAR(r.value, best, 1e-12);
    EXPECT_LE(r.evaluations, 729);
  }
}

/// How many of 20 random small problems DE solves to the brute-force optimum with `turns`.
int bruteForceHits(int L, const TurnSet& turns) {
  int hits = 0;
  for (int trial = 0; trial < 20; ++trial) {
    PlanningMap map = test::randomMap(16, 16, 100 + trial, 4, 2);
    WorldModel world(map.prior, map.obstacle, {0.9, 0.05});
    const FootprintTables tables({1500, 1500}, 1000.0, turns);
    RewardParams rp;
    rp.horizon = L;
    rp.end_time_s = 1e9;
    RewardEvaluator ev(world, tables, rp);
    Rng rng(trial);
    Pose start;
    do {
      start.cell = {2 + uniformIndex(rng, 12), 2 + uniformIndex(rng, 12)};
    } while (!world.enterable(start.cell));
    start.heading = uniformIndex(rng, 8);
    ev.begin(start, {}, false);
    const double best = bruteForce(ev, L, nullptr, turns).first;
    DeOptimizer de(L, {20, 40, 0.8, 0.7, 0.1}, turns);
    const std::vector<Turn> straight(L, 0);
    const DeResult r = de.optimize({straight}, rng, [&](const Turn* x) { return ev.value(x); });
    EXPECT_LE(r.value, best + 1e-12);
    EXPECT_GE(r.value, ev.value(straight.data()));         // never worse than a seed
    EXPECT_NEAR(ev.value(r.best.data()), r.value, 1e-12);  // a cache hit is the plan's value
    hits += std::abs(r.value - best) < 1e-12 ? 1 : 0;
  }
  return hits;
}

TEST(PlannerDe, ReachesTheBruteForceOptimumOnRandomSmallProblems) {
  EXPECT_GE(bruteForceHits(5, TurnSet(1)), 18);
}

TEST(PlannerDe, ReachesTheBruteForceOptimumWithLargerTurns) {
  EXPECT_GE(bruteForceHits(4, TurnSet(2)), 18);
  EXPECT_GE(bruteForceHits(4, TurnSet(4)), 16);
}

TEST(PlannerDe, TinyPopulationsAndZeroGenerationsWork) {
  for (int p : {1, 2, 3}) {
    DeOptimizer de(4, {p, 5, 0.8, 0.9});
    Rng rng(1);
    const DeResult r = de.optimize({{1, 1, 1, 1}}, rng, [](const Turn* x) {
      return -std::abs(x[0]) - std::abs(x[1]) - std::abs(x[2]) - std::abs(x[3]);
    });
    ASSERT_EQ(r.best.size(), 4U);
    for (Turn t : r.best) {
      EXPECT_GE(t, -1);
      EXPECT_LE(t, 1);
    }
  }
  DeOptimizer de(3, {5, 0, 0.5, 0.5});
  Rng rng(2);
  const DeResult r =
      de.optimize({{0, 1, 0}}, rng, [](const Turn* x) { return x[1] == 1 ? 1.0 : 0.0; });
  EXPECT_EQ(r.value, 1.0);  // the seed survives with G = 0
}

TEST(PlannerDe, GenesStayInTheTurnSet) {
  for (int m = 1; m <= 4; ++m) {
    const TurnSet turns(m);
    DeOptimizer de(6, {12, 10, 2.0, 0.9, 0.3}, turns);  // F = 2: mutants far outside the set
    Rng rng(static_cast<std::uint64_t>(m));
    std::set<Turn> seen;
    de.optimize({{9, -9, 0, 4, -4, 1}}, rng, [&](const Turn* x) {
      seen.insert(x, x + 6);
      return static_cast<double>(x[0] - x[5]);
    });
    EXPECT_EQ(*seen.begin(), turns.lowest()) << "max turn " << turns.maxTurnDeg();
    EXPECT_EQ(*seen.rbegin(), turns.highest()) << "max turn " << turns.maxTurnDeg();
  }
}

}  // namespace
}  // namespace deroa::planner
