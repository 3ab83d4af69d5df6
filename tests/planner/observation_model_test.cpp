// SPDX-License-Identifier: MIT
// The two observation models (mission.simulate) and the POS curve of metrics.json.
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "deroa/planner/experiment.hpp"
#include "deroa/planner/metrics.hpp"
#include "deroa/planner/planner.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner {
namespace {

MissionConfig operational(int uavs, std::uint64_t seed) {
  MissionConfig c = test::smallConfig(uavs, seed);
  c.simulate = false;
  return c;
}

// Every look of an operational plan is a non-detection: the posterior of each cell is the
// prior updated n times with "not detected" (n = its looks), nothing is found, nothing is drawn.
TEST(ObservationModel, ExpectedLooksAreNonDetectionsOfTheSensor) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const PlanningMap map = test::randomMap(28, 31, seed, 4, 1);
    MissionConfig cfg = operational(2 + static_cast<int>(seed % 3), seed);
    cfg.detection.p_d = 0.6 + 0.1 * static_cast<double>(seed % 3);
    cfg.detection.p_fa = 0.02 * static_cast<double>(seed);
    const MissionResult r = planMission(map, cfg);
    EXPECT_TRUE(r.targets.empty());
    EXPECT_EQ(r.metrics.targets_total, 0);
    EXPECT_EQ(r.metrics.true_detections, 0);
    EXPECT_EQ(r.metrics.false_alarms, 0);
    int looked = 0;
    for (int row = 0; row < map.prior.rows(); ++row) {
      for (int col = 0; col < map.prior.cols(); ++col) {
        double p = map.prior(row, col);
        for (int k = 0; k < r.looks(row, col); ++k) {
          const double miss = p * (1.0 - cfg.detection.p_d);
          p = static_cast<float>(miss / (miss + (1.0 - p) * (1.0 - cfg.detection.p_fa)));
        }
        looked += r.looks(row, col) > 0 ? 1 : 0;
        ASSERT_NEAR(r.posterior(row, col), p, 1e-6)
            << "seed " << seed << " cell " << row << "," << col << " looks " << r.looks(row, col);
      }
    }
    EXPECT_GT(looked, 0);
  }
}

// The operational plan does not depend on a simulated outcome: the number of simulated targets
// (and so every random report) changes nothing; with the simulation it does change the map.
TEST(ObservationModel, OperationalPlansDoNotDependOnTheSimulation) {
  const PlanningMap map = test::randomMap(30, 30, 7, 5, 1);
  MissionConfig a = operational(3, 7);
  MissionConfig b = a;
  a.target_count = 0;
  b.target_count = 40;
  const MissionResult ra = planMission(map, a);
  const MissionResult rb = planMission(map, b);
  ASSERT_EQ(ra.uavs.size(), rb.uavs.size());
  for (std::size_t u = 0; u < ra.uavs.size(); ++u) {
    ASSERT_EQ(ra.uavs[u].track.size(), rb.uavs[u].track.size());
    for (std::size_t k = 0; k < ra.uavs[u].track.size(); ++k) {
      EXPECT_EQ(ra.uavs[u].track[k].cell, rb.uavs[u].track[k].cell) << "UAV " << u << " step " << k;
    }
  }
  b.simulate = true;
  const MissionResult simulated = planMission(map, b);
  EXPECT_EQ(simulated.metrics.targets_total, 40);
  EXPECT_GT(simulated.metrics.false_alarms, 0);
  EXPECT_NE(cv::norm(simulated.posterior.mat(), rb.posterior.mat(), cv::NORM_INF), 0.0);
}

// POS over time: one sample a minute, never falling, never above its bound, ending at Eq. 9
// (recomputed from the look counts) — for both models, with and without a fault.
TEST(ObservationModel, PosOverTimeClimbsWithinItsBoundToEquationNine) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const PlanningMap map = test::randomMap(26, 33, seed, 4, 2);
    MissionConfig cfg = test::smallConfig(2 + static_cast<int>(seed % 3), seed);
    cfg.simulate = seed % 2 == 0;
    cfg.duration_s = 60.0 * (25.0 + 7.5 * static_cast<double>(seed));  // not always whole minutes
    if (seed == 3) {
      cfg.fault_mode = FaultMode::Scheduled;
      cfg.scheduled_faults = {{1, 600.0}};
    }
    const MissionResult r = planMission(map, cfg);
    const auto& curve = r.metrics.pos_over_time;
    SCOPED_TRACE("seed " + std::to_string(seed));
    ASSERT_EQ(curve.size(), static_cast<std::size_t>(std::ceil(*cfg.duration_s / 60.0)));
    EXPECT_DOUBLE_EQ(curve.back().minute, *cfg.duration_s / 60.0);
    for (std::size_t k = 0; k < curve.size(); ++k) {
      EXPECT_LE(curve[k].pos, curve[k].bound + 1e-12) << "minute " << curve[k].minute;
      if (k > 0) {
        EXPECT_GE(curve[k].pos, curve[k - 1].pos);
        EXPECT_GE(curve[k].bound, curve[k - 1].bound);
        EXPECT_GT(curve[k].minute, curve[k - 1].minute);
      }
    }
    EXPECT_NEAR(curve.back().pos,
                discoveryProbability(map.prior, map.obstacle, r.looks, cfg.detection.p_d), 1e-9);
    EXPECT_NEAR(curve.back().bound, r.metrics.discovery_bound, 1e-12);
    EXPECT_GT(curve.front().pos, 0.0);  // the first frames are looks too
  }
}

// Coverage over time against a naive recount: at minute k, the enterable cells of every sensing
// frame flown by then (all of them again, per minute) over N_t, and over the high-probability
// cells; each within its swath bound, the last equal to Eq. 8 and the high-probability coverage.
TEST(ObservationModel, CoverageOverTimeMatchesANaiveRecountWithinItsBounds) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const PlanningMap map = test::randomMap(24, 31, seed, 4, 2);
    MissionConfig cfg = test::smallConfig(1 + static_cast<int>(seed % 3), seed);
    cfg.duration_s = 60.0 * (20.0 + 6.5 * static_cast<double>(seed));
    if (seed == 2) {
      cfg.fault_mode = FaultMode::Scheduled;
      cfg.scheduled_faults = {{1, 500.0}};
    }
    const MissionResult r = planMission(map, cfg);
    const FootprintTables tables(r.footprint, map.prior.spec().cell_size);
    const auto& curve = r.metrics.coverage_over_time;
    SCOPED_TRACE("seed " + std::to_string(seed));
    ASSERT_EQ(curve.size(), r.metrics.pos_over_time.size());
    const int cols = map.prior.cols();
    for (std::size_t k = 0; k < curve.size(); ++k) {
      std::set<int> seen;
      for (const auto& u : r.uavs) {
        for (const auto& p : u.track) {
          if (!p.sensing || p.time_s > 60.0 * static_cast<double>(k + 1) + 1e-9) continue;
          for (const int i : frameCells(tables, map.obstacle, p.cell, p.heading)) seen.insert(i);
        }
      }
      int high = 0, high_seen = 0, enterable = 0;
      for (int i = 0; i < static_cast<int>(map.prior.spec().cellCount()); ++i) {
        if (map.obstacle(i / cols, i % cols) != 0) continue;
        ++enterable;
        const bool is_high = map.prior(i / cols, i % cols) > cfg.high_probability_threshold;
        high += is_high ? 1 : 0;
        high_seen += is_high && seen.count(i) > 0 ? 1 : 0;
      }
      EXPECT_NEAR(curve[k].coverage, static_cast<double>(seen.size()) / enterable, 1e-12)
          << "minute " << curve[k].minute;
      if (high > 0) {
        EXPECT_NEAR(curve[k].high_prob_coverage, static_cast<double>(high_seen) / high, 1e-12);
      }
      EXPECT_LE(curve[k].coverage, curve[k].coverage_bound + 1e-12);
      EXPECT_LE(curve[k].high_prob_coverage, curve[k].high_prob_bound + 1e-12);
      EXPECT_DOUBLE_EQ(curve[k].minute, r.metrics.pos_over_time[k].minute);
    }
    EXPECT_DOUBLE_EQ(curve.back().coverage, r.metrics.coverage);
    EXPECT_DOUBLE_EQ(curve.back().high_prob_coverage, r.metrics.high_prob_coverage);
    EXPECT_DOUBLE_EQ(curve.back().coverage_bound, r.metrics.coverage_bound);
  }
}

// The time-discounted detection score against a naive recomputation: frames in time order, the
// detected mass after frame k from the look counts (Eq. 9 over frames 1..k), each increment
// weighted by γ^D, D the whole fleet's path flown by then; within its bound, equal to P(T) at γ
// = 1.
TEST(ObservationModel, DiscountedDetectionMatchesANaiveRecomputation) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const PlanningMap map = test::randomMap(22, 27, seed, 4, 2);
    for (const double gamma : {1.0, 0.97, 0.8}) {
      MissionConfig cfg = test::smallConfig(1 + static_cast<int>(seed), seed);
      cfg.duration_s = 60.0 * 25.0;
      cfg.discount_per_km = gamma;
      const MissionResult r = planMission(map, cfg);
      const FootprintTables tables(r.footprint, map.prior.spec().cell_size);
      struct Frame {
        double t;
        std::size_t uav, point;
      };
      std::vector<Frame> frames;
      for (std::size_t u = 0; u < r.uavs.size(); ++u) {
        for (std::size_t i = 0; i < r.uavs[u].track.size(); ++i) {
          if (r.uavs[u].track[i].sensing) frames.push_back({r.uavs[u].track[i].time_s, u, i});
        }
      }
      std::stable_sort(frames.begin(), frames.end(),
                       [](const Frame& a, const Frame& b) { return a.t < b.t; });
      geometry::Raster<std::int32_t> looks(map.prior.spec(), 0);
      double before = 0.0, score = 0.0;
      for (const Frame& f : frames) {
        const auto& p = r.uavs[f.uav].track[f.point];
        for (const int i : frameCells(tables, map.obstacle, p.cell, p.heading)) {
          ++looks(i / map.prior.cols(), i % map.prior.cols());
        }
        const double after =
            discoveryProbability(map.prior, map.obstacle, looks, cfg.detection.p_d);
        double fleet_m = 0.0;
        for (const auto& u : r.uavs) {
          for (std::size_t i = 1; i < u.track.size() && u.track[i].time_s <= f.t; ++i) {
            fleet_m += (u.track[i].xy - u.track[i - 1].xy).norm();
          }
        }
        score += (after - before) * std::pow(gamma, fleet_m / 1000.0);
        before = after;
      }
      SCOPED_TRACE("seed " + std::to_string(seed) + ", gamma " + std::to_string(gamma));
      EXPECT_NEAR(r.metrics.discounted_detection, score, 1e-5);
      EXPECT_LE(r.metrics.discounted_detection, r.metrics.discounted_detection_bound + 1e-9);
      EXPECT_LE(r.metrics.discounted_detection, r.metrics.cumulative_detection_probability + 1e-9);
      if (gamma == 1.0) {
        EXPECT_NEAR(r.metrics.discounted_detection, r.metrics.cumulative_detection_probability,
                    1e-5);
      } else {
        EXPECT_LT(r.metrics.discounted_detection, r.metrics.cumulative_detection_probability);
      }
    }
  }
}

TEST(ObservationModel, ExperimentsFlyTheSimulatedGroundTruth) {
  ExperimentConfig c;
  c.mission = operational(3, 1);
  c.planners = {"deroa"};
  c.fleet_sizes = {3};
  c.times_min = {20};
  c.runs = 1;
  for (const RunSpec& run : experimentRuns(c)) EXPECT_TRUE(runMission(c, run).simulate);
}

}  // namespace
}  // namespace deroa::planner
