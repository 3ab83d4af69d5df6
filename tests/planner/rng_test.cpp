// SPDX-License-Identifier: MIT
#include "deroa/planner/rng.hpp"

#include <random>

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

// Rng is MT19937-64 written out: the same numbers as std::mt19937_64 for any seed, through
// several state refreshes, and the standard's check value (the 10 000th draw of seed 5489).
TEST(PlannerRng, EngineIsStdMt19937_64) {
  const std::uint64_t seeds[] = {0,
                                 1,
                                 5489,
                                 42,
                                 0x9E3779B97F4A7C15ULL,
                                 ~0ULL,
                                 mixSeed(1, kUavStreamBase),
                                 mixSeed(7, kSensorStream)};
  for (const std::uint64_t seed : seeds) {
    Rng ours(seed);
    std::mt19937_64 reference(seed);
    for (int i = 0; i < 2000; ++i) {
      ASSERT_EQ(ours(), reference()) << "seed " << seed << " draw " << i;
    }
  }
  Rng standard;
  for (int i = 1; i < 10000; ++i) {
    standard();
  }
  EXPECT_EQ(standard(), 9981545732273789042ULL);
  Rng a(3);
  Rng b = a;  // copies continue identically (the coordinator stores engines by value)
  a();
  b();
  EXPECT_EQ(a(), b());
}

TEST(PlannerRng, MixSeedSeparatesStreams) {
  EXPECT_EQ(mixSeed(1, 2), 17911839290282890590ULL);
  EXPECT_NE(mixSeed(1, 2), mixSeed(1, 3));
  EXPECT_NE(mixSeed(1, 2), mixSeed(2, 2));
}

}  // namespace
}  // namespace deroa::planner
