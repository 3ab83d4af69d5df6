// SPDX-License-Identifier: MIT
#include "deroa/planner/statistics.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace deroa::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(PlannerStatistics, MeanAndSampleVariance) {
  const std::vector<double> x{2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(mean(x), 5.0);
  EXPECT_DOUBLE_EQ(sampleVariance(x), 32.0 / 7.0);  // Σ(x−5)² = 32, n − 1 = 7
  EXPECT_DOUBLE_EQ(sampleVariance({3.0}), 0.0);
}

TEST(PlannerStatistics, IncompleteBetaClosedForms) {
  // I_x(1, 1) = x; I_x(a, 1) = x^a; I_x(1, b) = 1 − (1 − x)^b.
  for (const double x : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
    EXPECT_NEAR(regularizedIncompleteBeta(1, 1, x), x, 1e-13);
    EXPECT_NEAR(regularizedIncompleteBeta(2.5, 1, x), std::pow(x, 2.5), 1e-13);
    EXPECT_NEAR(regularizedIncompleteBeta(1, 3, x), 1 - std::pow(1 - x, 3), 1e-13);
  }
  // Symmetry I_x(a, b) = 1 − I_{1−x}(b, a).
  EXPECT_NEAR(regularizedIncompleteBeta(3.3, 7.1, 0.4),
              1 - regularizedIncompleteBeta(7.1, 3.3, 0.6), 1e-13);
}

TEST(PlannerStatistics, StudentTailMatchesClosedFormsForOneAndTwoDegrees) {
  for (const double t : {0.0, 0.3, 1.0, 2.5, 10.0}) {
    // ν = 1 (Cauchy): P(|T| ≥ t) = 1 − (2/π)·atan t.
    EXPECT_NEAR(studentTTwoSidedP(t, 1.0), 1 - 2 / kPi * std::atan(t), 1e-12);
    // ν = 2: P(|T| ≥ t) = 1 − t/√(2 + t²).
    EXPECT_NEAR(studentTTwoSidedP(t, 2.0), 1 - t / std::sqrt(2 + t * t), 1e-12);
  }
  // Large ν approaches the normal: P(|Z| ≥ 1.959964) = 0.05.
  EXPECT_NEAR(studentTTwoSidedP(1.959964, 1e7), 0.05, 1e-5);
  // Table value: t_{0.975, 10} = 2.228139 (two-sided 5 %).
  EXPECT_NEAR(studentTTwoSidedP(2.228139, 10), 0.05, 1e-6);
}

TEST(PlannerStatistics, WelchMatchesRsSleepExample) {
  // Student's sleep data (Cushny & Peebles 1905, "Student" 1908), R's `sleep` data set. R's
  // documented example t.test(extra ~ group, data = sleep) (Welch by default) prints
  // "t = -1.8608, df = 17.776, p-value = 0.07939".
  const std::vector<double> g1{0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
  const std::vector<double> g2{1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};
  const WelchResult r = welchTTest(g1, g2);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.t, -1.8608, 5e-5);
  EXPECT_NEAR(r.df, 17.776, 5e-4);
  EXPECT_NEAR(r.p_value, 0.07939, 5e-6);
}

TEST(PlannerStatistics, WelchDegenerateCases) {
  EXPECT_FALSE(welchTTest({1.0}, {1.0, 2.0}).valid);
  EXPECT_DOUBLE_EQ(welchTTest({1, 1, 1}, {1, 1}).p_value, 1.0);
  EXPECT_DOUBLE_EQ(welchTTest({1, 1, 1}, {2, 2}).p_value, 0.0);
  EXPECT_TRUE(welchTTest({1, 1, 1}, {2, 2}).no_variance) << "tables print n/a, not p = 0";
  EXPECT_FALSE(welchTTest({1, 2, 1}, {2, 2}).no_variance);
}

}  // namespace
}  // namespace deroa::planner
