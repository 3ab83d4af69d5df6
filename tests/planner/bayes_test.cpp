// SPDX-License-Identifier: MIT
#include <cmath>

#include <gtest/gtest.h>

#include "deroa/planner/rng.hpp"
#include "deroa/planner/world_model.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

TEST(PlannerBayes, MatchesHandComputedValues) {
  const DetectionModel m{0.9, 0.05};
  // p = 0.5: detection 0.45 / (0.45 + 0.025); no detection 0.05 / (0.05 + 0.475).
  EXPECT_NEAR(bayesUpdate(0.5, true, m), 0.45 / 0.475, 1e-15);
  EXPECT_NEAR(bayesUpdate(0.5, true, m), 0.9473684210526315, 1e-12);
  EXPECT_NEAR(bayesUpdate(0.5, false, m), 0.09523809523809523, 1e-12);
  // p = 0.2: detection 0.18 / 0.22; no detection 0.02 / 0.78.
  EXPECT_NEAR(bayesUpdate(0.2, true, m), 0.8181818181818182, 1e-12);
  EXPECT_NEAR(bayesUpdate(0.2, false, m), 0.02564102564102564, 1e-12);
  // A different sensor: P_d = 0.7, P_fa = 0.2, p = 0.6.
  const DetectionModel m2{0.7, 0.2};
  EXPECT_NEAR(bayesUpdate(0.6, true, m2), 0.42 / (0.42 + 0.08), 1e-12);   // 0.84
  EXPECT_NEAR(bayesUpdate(0.6, false, m2), 0.18 / (0.18 + 0.32), 1e-12);  // 0.36
}

TEST(PlannerBayes, PerfectSensorEdgeCasesGiveNoNaN) {
  const DetectionModel perfect{1.0, 0.0};
  EXPECT_DOUBLE_EQ(bayesUpdate(0.3, true, perfect), 1.0);
  EXPECT_DOUBLE_EQ(bayesUpdate(0.3, false, perfect), 0.0);
  // Impossible observations (0/0) leave p unchanged.
  EXPECT_DOUBLE_EQ(bayesUpdate(0.0, true, perfect), 0.0);
  EXPECT_DOUBLE_EQ(bayesUpdate(1.0, false, perfect), 1.0);
  // Certain cells stay certain.
  EXPECT_DOUBLE_EQ(bayesUpdate(1.0, true, perfect), 1.0);
  EXPECT_DOUBLE_EQ(bayesUpdate(0.0, false, perfect), 0.0);
  // P_d = 1, P_fa = 1: the sensor always reports; no-detection is impossible.
  const DetectionModel always{1.0, 1.0};
  EXPECT_DOUBLE_EQ(bayesUpdate(0.4, false, always), 0.4);
  EXPECT_DOUBLE_EQ(bayesUpdate(0.4, true, always), 0.4);  // uninformative
  // P_d = 0, P_fa = 0: never reports; a detection is impossible.
  const DetectionModel never{0.0, 0.0};
  EXPECT_DOUBLE_EQ(bayesUpdate(0.4, true, never), 0.4);
  EXPECT_DOUBLE_EQ(bayesUpdate(0.4, false, never), 0.4);
  for (double p : {0.0, 1e-300, 0.5, 1.0 - 1e-16, 1.0}) {
    for (const auto& model : {perfect, always, never, DetectionModel{0.9, 0.05}}) {
      for (bool d : {true, false}) {
        const double q = bayesUpdate(p, d, model);
        EXPECT_FALSE(std::isnan(q));
        EXPECT_GE(q, 0.0);
        EXPECT_LE(q, 1.0);
      }
    }
  }
}

// Odds form of Eq. 3: posterior odds = prior odds · likelihood ratio, on random inputs.
TEST(PlannerBayes, OddsFormIdentityOnRandomInputs) {
  Rng rng(11);
  for (int i = 0; i < 2000; ++i) {
    const double p = 0.001 + 0.998 * uniform01(rng);
    const DetectionModel m{0.05 + 0.9 * uniform01(rng), 0.01 + 0.5 * uniform01(rng)};
    const bool d = uniform01(rng) < 0.5;
    const double q = bayesUpdate(p, d, m);
    const double lr = d ? m.p_d / m.p_fa : (1.0 - m.p_d) / (1.0 - m.p_fa);
    EXPECT_NEAR(q / (1.0 - q), p / (1.0 - p) * lr, 1e-9 * (1.0 + p / (1.0 - p) * lr));
  }
}

TEST(PlannerBayes, WorldModelUpdatesCellAndLookCount) {
  PlanningMap map = test::randomMap(5, 6, 1);
  map.prior(2, 3) = 0.5F;
  map.obstacle(0, 0) = 1;
  WorldModel w(map.prior, map.obstacle, {0.9, 0.05});
  EXPECT_FALSE(w.enterable({0, 0}));
  EXPECT_FALSE(w.enterable({-1, 2}));
  EXPECT_FALSE(w.enterable({5, 0}));
  EXPECT_TRUE(w.enterable({2, 3}));
  w.observe({2, 3}, false);
  w.observe({2, 3}, false);
  EXPECT_EQ(w.looks({2, 3}), 2);
  const double once = bayesUpdate(0.5, false, {0.9, 0.05});
  EXPECT_NEAR(w.probability({2, 3}), bayesUpdate(once, false, {0.9, 0.05}), 1e-6);
  EXPECT_NEAR(w.prior({2, 3}), 0.5, 1e-7);
  const auto post = w.posterior();
  EXPECT_FLOAT_EQ(post(2, 3), static_cast<float>(w.probability({2, 3})));
  EXPECT_FLOAT_EQ(post(1, 1), map.prior(1, 1));
  EXPECT_EQ(w.lookCounts()(2, 3), 2);
  EXPECT_EQ(w.lookCounts()(1, 1), 0);
}

}  // namespace
}  // namespace deroa::planner
