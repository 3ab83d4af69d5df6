// SPDX-License-Identifier: MIT
#include "deroa/planner/plan_cache.hpp"

#include <cmath>
#include <set>
#include <vector>

#include <gtest/gtest.h>

namespace deroa::planner {
namespace {

TEST(PlannerPlanCache, EveryPlanOfEveryTurnSetHasItsOwnCode) {
  const int L = 4;
  for (int m = 1; m <= 4; ++m) {
    const TurnSet turns(m);
    const PlanCache cache(L, turns);
    ASSERT_TRUE(cache.enabled());
    const auto space = static_cast<std::size_t>(std::pow(turns.size(), L));
    std::set<std::size_t> codes;
    std::vector<Turn> plan(L, turns.lowest());
    for (std::size_t n = 0; n < space; ++n) {
      const std::size_t code = cache.code(plan.data());
      EXPECT_LT(code, space);
      codes.insert(code);
      for (int j = L - 1; j >= 0 && ++plan[j] > turns.highest(); --j) {
        plan[j] = turns.lowest();  // next plan, as an odometer
      }
    }
    EXPECT_EQ(codes.size(), space) << "max turn " << turns.maxTurnDeg();
  }
}

TEST(PlannerPlanCache, OnlyPlanSpacesUpTo2To20AreCached) {
  EXPECT_TRUE(PlanCache(12, TurnSet(1)).enabled());   // 3^12 ≈ 2^19
  EXPECT_FALSE(PlanCache(13, TurnSet(1)).enabled());  // 3^13 > 2^20
  EXPECT_TRUE(PlanCache(8, TurnSet(2)).enabled());    // 5^8 ≈ 2^18.6
  EXPECT_FALSE(PlanCache(9, TurnSet(2)).enabled());
  EXPECT_TRUE(PlanCache(6, TurnSet(4)).enabled());  // 8^6 = 2^18
  EXPECT_FALSE(PlanCache(7, TurnSet(4)).enabled());
}

TEST(PlannerPlanCache, StoredValuesLastOnePlanningCall) {
  PlanCache cache(3, TurnSet(4));
  const std::vector<Turn> reversal{4, -3, 0};
  double v = 0.0;
  cache.nextCall();
  EXPECT_FALSE(cache.lookup(cache.code(reversal.data()), v));
  cache.store(cache.code(reversal.data()), 0.25);
  ASSERT_TRUE(cache.lookup(cache.code(reversal.data()), v));
  EXPECT_EQ(v, 0.25);
  cache.nextCall();
  EXPECT_FALSE(cache.lookup(cache.code(reversal.data()), v));
}

}  // namespace
}  // namespace deroa::planner
