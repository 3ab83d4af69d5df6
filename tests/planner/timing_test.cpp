// SPDX-License-Identifier: MIT
// Prints the paper-scale run (118 × 121 cells of 1 km, 10 UAVs, 150 min, default settings).
// No timing assertions: this is a measurement, not a pass/fail criterion.
#include <chrono>
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>

#include "deroa/planner/planner.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

/// A road-like prior: a few straight and curved roads with a 5 km Gaussian buffer, plus noise,
/// and a couple of no-fly boxes — the shape of the paper's Figure 2, not its data.
PlanningMap paperScaleMap() {
  const auto spec = test::makeSpec(118, 121);
  PlanningMap map;
  map.prior = geometry::Raster<float>(spec, 0.0F);
  map.obstacle = geometry::Raster<std::uint8_t>(spec, 0);
  Rng rng(2024);
  const double sigma = 5.0;
  for (int road = 0; road < 6; ++road) {
    const double r0 = uniform01(rng) * 118;
    const double c0 = uniform01(rng) * 121;
    const double ang = uniform01(rng) * 3.14159;
    const double bend = (uniform01(rng) - 0.5) * 0.02;
    for (double s = -120; s <= 120; s += 0.5) {
      const double a = ang + bend * s;
      const double rr = r0 + s * std::sin(a);
      const double cc = c0 + s * std::cos(a);
      if (rr < -10 || rr > 128 || cc < -10 || cc > 131) {
        continue;
      }
      for (int r = std::max(0, static_cast<int>(rr) - 12);
           r < std::min(118, static_cast<int>(rr) + 12); ++r) {
        for (int c = std::max(0, static_cast<int>(cc) - 12);
             c < std::min(121, static_cast<int>(cc) + 12); ++c) {
          const double d2 = (r - rr) * (r - rr) + (c - cc) * (c - cc);
          const float v = static_cast<float>(0.95 * std::exp(-d2 / (2 * sigma * sigma)));
          map.prior(r, c) = std::max(map.prior(r, c), v);
        }
      }
    }
  }
  for (int r = 0; r < 118; ++r) {
    for (int c = 0; c < 121; ++c) {
      map.prior(r, c) =
          std::min(1.0F, map.prior(r, c) + 0.05F * static_cast<float>(uniform01(rng)));
    }
  }
  for (auto [r0, c0, h, w] :
       {std::array<int, 4>{20, 80, 8, 12}, std::array<int, 4>{70, 20, 10, 6}}) {
    for (int r = r0; r < r0 + h; ++r) {
      for (int c = c0; c < c0 + w; ++c) {
        map.obstacle(r, c) = 1;
        map.prior(r, c) = 0.0F;
      }
    }
    const double x0 = spec.origin.x() + c0 * 1000.0 + 1;
    const double x1 = spec.origin.x() + (c0 + w) * 1000.0 - 1;
    const double y1 = spec.origin.y() - r0 * 1000.0 - 1;
    const double y0 = spec.origin.y() - (r0 + h) * 1000.0 + 1;
    geometry::Polygon poly;
    poly.outer = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    map.obstacles.push_back(poly);
  }
  return map;
}

TEST(PlannerTiming, PaperScaleTenUavs150Minutes) {
  const PlanningMap map = paperScaleMap();
  MissionConfig cfg;  // defaults: 10 UAVs, 150 min, 80 km/h, R = 5 km, L = 8, P = 24, G = 24
  cfg.fault_mode = FaultMode::Scheduled;
  cfg.scheduled_faults = {{3, 20.0 * 60.0}};
  const auto t0 = std::chrono::steady_clock::now();
  const MissionResult r = planMission(map, cfg);
  const double total_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto j = test::missionJsonOf(r).dump();
  std::cout << summaryText(r);
  std::cout << "  planMission wall time: " << total_ms << " ms; mission.json " << j.size()
            << " bytes; reward evaluations " << r.metrics.timing.reward_evaluations
            << ", cache hits " << r.metrics.timing.cache_hits << "\n";
  EXPECT_EQ(r.uavs.size(), 10U);
  EXPECT_LE(r.metrics.coverage, r.metrics.coverage_bound + 1e-12);
  EXPECT_LE(r.metrics.discovery_probability, r.metrics.discovery_bound + 1e-12);
  RecordProperty("mission_ms", std::to_string(total_ms));
}

}  // namespace
}  // namespace deroa::planner
