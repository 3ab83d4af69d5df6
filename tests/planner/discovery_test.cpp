// SPDX-License-Identifier: MIT
#include <algorithm>
#include <functional>

#include <gtest/gtest.h>

#include "deroa/planner/metrics.hpp"
#include "deroa/planner/planner.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

std::vector<std::vector<int>> framesOf(const MissionResult& r, const PlanningMap& map,
                                       const FootprintTables& tables) {
  std::vector<std::vector<int>> frames;
  for (const auto& u : r.uavs) {
    for (const auto& p : u.track) {
      frames.push_back(frameCells(tables, map.obstacle, p.cell, p.heading));
    }
  }
  return frames;
}

// Eq. 9 with m_i the conditional detection probability of frame i, computed step by step,
// equals Σ q(c)(1 − (1−P_d)^looks(c)) on random missions (and equals the reported metric).
TEST(PlannerDiscovery, StepwiseEq9EqualsClosedFormOnRandomMissions) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const PlanningMap map = test::randomMap(30, 32, seed, 5, 3);
    MissionConfig cfg = test::smallConfig(3, seed);
    cfg.detection.p_d = 0.5 + 0.1 * static_cast<double>(seed % 5);
    cfg.duration_s = 40.0 * 60.0;
    const MissionResult r = planMission(map, cfg);
    const FootprintTables tables(r.footprint, map.prior.spec().cell_size);
    const auto frames = framesOf(r, map, tables);
    // The frames reproduce the look counts.
    geometry::Raster<std::int32_t> looks(map.prior.spec(), 0);
    for (const auto& f : frames) {
      for (int i : f) {
        ++looks(i / map.prior.cols(), i % map.prior.cols());
      }
    }
    ASSERT_EQ(cv::norm(looks.mat(), r.looks.mat(), cv::NORM_INF), 0.0);
    const double stepwise =
        discoveryProbabilityStepwise(map.prior, map.obstacle, frames, cfg.detection.p_d);
    const double closed = discoveryProbability(map.prior, map.obstacle, r.looks, cfg.detection.p_d);
    EXPECT_NEAR(stepwise, closed, 1e-9) << "seed " << seed;
    EXPECT_NEAR(r.metrics.discovery_probability, closed, 1e-12);
    EXPECT_GT(closed, 0.0);
    // Frame order does not matter for the product.
    auto reversed = frames;
    std::reverse(reversed.begin(), reversed.end());
    EXPECT_NEAR(discoveryProbabilityStepwise(map.prior, map.obstacle, reversed, cfg.detection.p_d),
                closed, 1e-9);
  }
}

TEST(PlannerDiscovery, IdentityOnRandomFramesIncludingPerfectSensor) {
  const PlanningMap map = test::randomMap(12, 14, 4, 3, 1);
  Rng rng(4);
  for (double p_d : {0.3, 0.9, 1.0}) {
    std::vector<std::vector<int>> frames;
    geometry::Raster<std::int32_t> looks(map.prior.spec(), 0);
    for (int k = 0; k < 60; ++k) {
      std::vector<int> f;
      for (int i = 0; i < 12 * 14; ++i) {
        if (map.obstacle(i / 14, i % 14) == 0 && uniform01(rng) < 0.05) {
          f.push_back(i);
          ++looks(i / 14, i % 14);
        }
      }
      frames.push_back(f);
    }
    EXPECT_NEAR(discoveryProbabilityStepwise(map.prior, map.obstacle, frames, p_d),
                discoveryProbability(map.prior, map.obstacle, looks, p_d), 1e-9)
        << "P_d " << p_d;
  }
}

// Metrics never exceed their physical bounds; the coverage counts match a naive recount.
TEST(PlannerDiscovery, MetricsStayWithinPhysicalBounds) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const PlanningMap map = test::randomMap(30 + static_cast<int>(seed), 35, seed, 4, 2);
    MissionConfig cfg = test::smallConfig(2 + static_cast<int>(seed % 3), seed);
    cfg.sensor_radius_m = seed % 2 == 0 ? 2500.0 : 300.0;
    cfg.duration_s = (20.0 + 10.0 * static_cast<double>(seed)) * 60.0;
    if (seed == 3) {
      cfg.fault_mode = FaultMode::Scheduled;
      cfg.scheduled_faults = {{1, 600.0}};
    }
    const MissionResult r = planMission(map, cfg);
    const Metrics& m = r.metrics;
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_LE(m.coverage, m.coverage_bound + 1e-12);
    EXPECT_LE(m.coverage_working, m.coverage_bound_working + 1e-12);
    EXPECT_LE(m.discovery_probability, m.discovery_bound + 1e-12);
    EXPECT_LE(m.coverage, m.reach_bound + 1e-12);
    EXPECT_GT(m.reach_bound, 0.0);
    EXPECT_LE(m.high_prob_coverage, 1.0);
    EXPECT_LE(m.targets_found, m.targets_total);
    // Naive recount of covered cells and the best-cells bound.
    int covered = 0;
    int enterable = 0;
    std::vector<double> q;
    double mass = 0.0;
    for (int rr = 0; rr < map.prior.rows(); ++rr) {
      for (int c = 0; c < map.prior.cols(); ++c) {
        if (map.obstacle(rr, c) == 0) {
          ++enterable;
          covered += r.looks(rr, c) > 0 ? 1 : 0;
          q.push_back(map.prior(rr, c));
          mass += map.prior(rr, c);
        } else {
          EXPECT_EQ(r.looks(rr, c), 0) << "obstacle cells are never observed";
        }
      }
    }
    EXPECT_EQ(m.enterable_cells, enterable);
    EXPECT_EQ(m.covered_cells, covered);
    EXPECT_NEAR(m.coverage, static_cast<double>(covered) / enterable, 1e-15);
    // Discovery ≤ prior mass of the covered cells ≤ the best `covered` cells' mass.
    std::sort(q.begin(), q.end(), std::greater<>());
    double top = 0.0;
    for (int i = 0; i < covered; ++i) {
      top += q[static_cast<std::size_t>(i)] / mass;
    }
    EXPECT_LE(m.discovery_probability, top + 1e-9);
    EXPECT_LE(top, m.discovery_bound + 1e-9);
  }
}

}  // namespace
}  // namespace deroa::planner
