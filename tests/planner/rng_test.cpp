// SPDX-License-Identifier: MIT
#include "deroa/planner/rng.hpp"

#include <gtest/gtest.h>

namespace deroa::planner {
namespace {

// Recorded values: the engine is fixed by the standard and uniform01 is ours, so these must
// be the same with any standard library.
TEST(PlannerRng, Uniform01MatchesRecordedValues) {
  Rng rng(42);
  EXPECT_DOUBLE_EQ(uniform01(rng), 0.75515553295453897);
  EXPECT_DOUBLE_EQ(uniform01(rng), 0.63903139385469743);
  EXPECT_DOUBLE_EQ(uniform01(rng), 0.7521452007480266);
}

TEST(PlannerRng, UniformIndexMatchesRecordedValuesAndStaysInRange) {
  Rng rng(7);
  const int expected[] = {2, 2, 0, 2, 0};
  for (int e : expected) {
    EXPECT_EQ(uniformIndex(rng, 3), e);
  }
  int counts[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 50000; ++i) {
    const int v = uniformIndex(rng, 5);
    ASSERT_GE(v, 0);
    ASSERT_LT(v, 5);
    ++counts[v];
  }
  for (int c : counts) {
    EXPECT_NEAR(c, 10000, 500);
  }
}

TEST(PlannerRng, Uniform01InUnitIntervalWithMeanHalf) {
  Rng rng(3);
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000.0, 0.5, 0.005);
}

TEST(PlannerRng, MixSeedSeparatesStreams) {
  EXPECT_EQ(mixSeed(1, 2), 17911839290282890590ULL);
  EXPECT_NE(mixSeed(1, 2), mixSeed(1, 3));
  EXPECT_NE(mixSeed(1, 2), mixSeed(2, 2));
}

}  // namespace
}  // namespace deroa::planner
