// SPDX-License-Identifier: MIT
// Target motion (targets.motion): the prediction against a naive per-cell reference, mass
// conservation, windows and forecasts against whole-map prediction, simulated targets against
// the prediction, P(t) by hand, and the planner leading a drifting target.
#include "deroa/planner/target_motion.hpp"

#include <cmath>
#include <map>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "deroa/planner/metrics.hpp"
#include "deroa/planner/mission_setup.hpp"
#include "deroa/planner/planner.hpp"
#include "deroa/planner/search_simulation.hpp"

#include "planner_test_support.hpp"

namespace deroa::planner::test {
namespace {

using Distribution = std::map<int, double>;  // grid index → probability

/// The naive reference: one walker's distribution after step k, process by process, cell by
/// cell, written from the documented model (not from the implementation's loops).
class NaiveMotion {
 public:
  NaiveMotion(const MotionConfig& config, const geometry::GridSpec& spec,
              const geometry::Raster<float>& roads, double step_s)
      : c_(config), spec_(spec), roads_(roads), step_s_(step_s) {}

  bool road(int i) const {
    return c_.roads && !roads_.empty() &&
           roads_(i / spec_.cols, i % spec_.cols) >= c_.roads->min_buffer;
  }

  std::vector<int> neighbours(int i, bool on_road) const {
    std::vector<int> out;
    const int r = i / spec_.cols;
    const int c = i % spec_.cols;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int rr = r + dr;
        const int cc = c + dc;
        if ((dr == 0 && dc == 0) || rr < 0 || rr >= spec_.rows || cc < 0 || cc >= spec_.cols) {
          continue;
        }
        if (road(rr * spec_.cols + cc) == on_road) out.push_back(rr * spec_.cols + cc);
      }
    }
    return out;
  }

  std::vector<double> kernel() const {
    const double d = c_.diffusion_speed_mps
                         ? *c_.diffusion_speed_mps * *c_.diffusion_speed_mps * step_s_ / 4.0
                         : c_.diffusion_m2_per_s;
    const double var = 2.0 * d * step_s_ / (spec_.cell_size * spec_.cell_size);
    if (var == 0.0) return {1.0};
    if (var <= 2.0 / 3.0) return {var / 2, 1 - var, var / 2};
    const int radius = static_cast<int>(std::ceil(3 * std::sqrt(var)));
    std::vector<double> k;
    for (int i = -radius; i <= radius; ++i) k.push_back(std::exp(-0.5 * i * i / var));
    const double sum = std::accumulate(k.begin(), k.end(), 0.0);
    for (double& w : k) w /= sum;
    return k;
  }

  double driftAt(double t, bool east) const {
    double x = 0.0;
    for (std::size_t i = 0; i < c_.drift.size(); ++i) {
      const double to = i + 1 < c_.drift.size() ? c_.drift[i + 1].from_s : 1e300;
      const double dt = std::min(t, to) - c_.drift[i].from_s;
      if (dt > 0) x += (east ? c_.drift[i].east_mps : c_.drift[i].north_mps) * dt;
    }
    return x;
  }

  Distribution step(const Distribution& in, int k) const {
    Distribution d = in;
    if (c_.roads) {
      const double v = c_.roads->speed_mps;
      const double leave = 1.0 - std::pow(1.0 - c_.roads->leave_per_km, v * step_s_ / 1000.0);
      const int subs = static_cast<int>(std::ceil(v * step_s_ / spec_.cell_size));
      const double move = subs > 0 ? v * step_s_ / spec_.cell_size / subs : 0.0;
      d = spread(d, leave, false);
      for (int s = 0; s < subs; ++s) d = spread(d, move, true);
    }
    const std::vector<double> kern = kernel();
    const int half = static_cast<int>(kern.size()) / 2;
    Distribution e;
    for (const auto& [i, p] : d) {
      if (road(i)) {
        e[i] += p;
        continue;
      }
      for (int a = 0; a < static_cast<int>(kern.size()); ++a) {
        for (int b = 0; b < static_cast<int>(kern.size()); ++b) {
          const int r = i / spec_.cols + a - half;
          const int c = i % spec_.cols + b - half;
          if (r >= 0 && r < spec_.rows && c >= 0 && c < spec_.cols) {
            e[r * spec_.cols + c] += p * kern[a] * kern[b];
          }
        }
      }
    }
    auto whole = [&](double m) {
      return static_cast<int>(std::floor(m / spec_.cell_size + 0.5 + 1e-9));
    };
    const int dcol = whole(driftAt(k * step_s_, true)) - whole(driftAt((k - 1) * step_s_, true));
    const int drow =
        -(whole(driftAt(k * step_s_, false)) - whole(driftAt((k - 1) * step_s_, false)));
    Distribution out;
    for (const auto& [i, p] : e) {
      const int r = i / spec_.cols + drow;
      const int c = i % spec_.cols + dcol;
      if (r >= 0 && r < spec_.rows && c >= 0 && c < spec_.cols) out[r * spec_.cols + c] += p;
    }
    return out;
  }

 private:
  /// On road cells, `share` of the mass goes evenly to the road (or off-road) neighbours.
  Distribution spread(const Distribution& in, double share, bool to_road) const {
    Distribution out;
    for (const auto& [i, p] : in) {
      const std::vector<int> to = road(i) ? neighbours(i, to_road) : std::vector<int>{};
      if (to.empty() || share == 0.0) {
        out[i] += p;
        continue;
      }
      out[i] += p * (1.0 - share);
      for (const int j : to) out[j] += p * share / static_cast<double>(to.size());
    }
    return out;
  }

  MotionConfig c_;
  geometry::GridSpec spec_;
  geometry::Raster<float> roads_;
  double step_s_;
};

/// A road network: a horizontal and a diagonal road (road_buffer 1) on a faint halo.
geometry::Raster<float> roadBand(const geometry::GridSpec& spec) {
  geometry::Raster<float> band(spec, 0.2f);
  for (int c = 0; c < spec.cols; ++c) band(spec.rows / 2, c) = 1.0f;
  for (int k = 0; k < std::min(spec.rows, spec.cols); ++k) band(k, k) = 1.0f;
  return band;
}

std::vector<float> randomMass(const geometry::GridSpec& spec, Rng& rng) {
  std::vector<float> m(static_cast<std::size_t>(spec.cellCount()));
  for (float& v : m) v = static_cast<float>(uniform01(rng) < 0.3 ? 0.0 : uniform01(rng));
  return m;
}

std::vector<MotionConfig> motions() {
  std::vector<MotionConfig> out;
  MotionConfig drift;
  drift.drift = {{0.0, 3.0, -1.0}, {400.0, -2.0, 4.5}};
  out.push_back(drift);
  MotionConfig walk;
  walk.diffusion_speed_mps = 2.0;  // σ² < 2/3 cell²: the three-tap kernel
  out.push_back(walk);
  MotionConfig wide;
  wide.diffusion_m2_per_s = 400.0;  // the sampled Gaussian
  wide.drift = {{0.0, 1.0, 1.0}};
  out.push_back(wide);
  MotionConfig roads;
  roads.roads = RoadMotion{25.0, 0.3, 0.9};  // two sub-steps per step
  roads.diffusion_speed_mps = 1.0;
  out.push_back(roads);
  return out;
}

TEST(TargetMotion, PredictionEqualsTheNaivePerCellReference) {
  const geometry::GridSpec spec = makeSpec(11, 14, 500.0);
  const geometry::Raster<float> roads = roadBand(spec);
  Rng rng(7);
  for (const MotionConfig& config : motions()) {
    const double step_s = 40.0;
    const TargetMotion motion(config, spec, roads, step_s);
    const NaiveMotion naive(config, spec, roads, step_s);
    std::vector<float> mass = randomMass(spec, rng);
    std::vector<double> expected(mass.begin(), mass.end());
    for (int k = 1; k <= 15; ++k) {
      std::vector<double> next(expected.size(), 0.0);
      for (std::size_t i = 0; i < expected.size(); ++i) {
        if (expected[i] == 0.0) continue;
        for (const auto& [j, p] : naive.step({{static_cast<int>(i), 1.0}}, k)) {
          next[static_cast<std::size_t>(j)] += expected[i] * p;
        }
      }
      expected = next;
      const double before = std::accumulate(mass.begin(), mass.end(), 0.0);
      const double escaped = motion.predict(mass, k);
      const double after = std::accumulate(mass.begin(), mass.end(), 0.0);
      EXPECT_NEAR(before, after + escaped, 1e-4 * before) << "step " << k;
      for (std::size_t i = 0; i < mass.size(); ++i) {
        ASSERT_GE(mass[i], 0.0f);
        ASSERT_NEAR(mass[i], expected[i], 1e-4 * (1.0 + expected[i]))
            << "step " << k << " cell " << i;
      }
    }
  }
}

TEST(TargetMotion, MassIsConservedAwayFromTheEdges) {
  const geometry::GridSpec spec = makeSpec(41, 41, 100.0);
  const geometry::Raster<float> roads = roadBand(spec);
  for (const MotionConfig& config : motions()) {
    if (!config.drift.empty()) continue;  // drift carries the mass to an edge
    const TargetMotion motion(config, spec, roads, 10.0);
    std::vector<float> mass(static_cast<std::size_t>(spec.cellCount()), 0.0f);
    mass[static_cast<std::size_t>(20 * 41 + 20)] = 1.0f;
    for (int k = 1; k <= 5; ++k) EXPECT_NEAR(motion.predict(mass, k), 0.0, 1e-6);  // float sums
    EXPECT_NEAR(std::accumulate(mass.begin(), mass.end(), 0.0), 1.0, 1e-5);
  }
}

TEST(TargetMotion, DriftByWholeCellsIsExactAndDriftByHalfCellsMovesEveryOtherStep) {
  const geometry::GridSpec spec = makeSpec(10, 10, 100.0);
  MotionConfig config;
  config.drift = {{0.0, 100.0, 0.0}};  // one cell east per 1 s step
  const TargetMotion whole(config, spec, {}, 1.0);
  Rng rng(3);
  std::vector<float> mass = randomMass(spec, rng);
  const std::vector<float> start = mass;
  whole.predict(mass, 1);
  for (int r = 0; r < 10; ++r) {
    EXPECT_EQ(mass[static_cast<std::size_t>(r * 10)], 0.0f);
    for (int c = 1; c < 10; ++c) {
      EXPECT_EQ(mass[static_cast<std::size_t>(r * 10 + c)],
                start[static_cast<std::size_t>(r * 10 + c - 1)]);
    }
  }
  config.drift = {{0.0, 0.0, 50.0}};  // half a cell north per step
  const TargetMotion half(config, spec, {}, 1.0);
  int moved = 0;
  for (int k = 1; k <= 6; ++k) {
    const CellShift s = half.driftShift(k);
    EXPECT_EQ(s.dcol, 0);
    EXPECT_TRUE(s.drow == 0 || s.drow == -1);
    moved -= s.drow;
    EXPECT_EQ(moved, (k + 1) / 2) << "step " << k;
  }
}

TEST(TargetMotion, WindowsAreExactInsideTheirMargin) {
  const geometry::GridSpec spec = makeSpec(30, 34, 200.0);
  const geometry::Raster<float> roads = roadBand(spec);
  Rng rng(11);
  for (const MotionConfig& config : motions()) {
    const TargetMotion motion(config, spec, roads, 30.0);
    const int g = motion.reachPerStep();
    for (int trial = 0; trial < 10; ++trial) {
      std::vector<float> full = randomMass(spec, rng);
      std::vector<float> windowed = full;
      const CellRect w{0 + uniformIndex(rng, 11), 0 + uniformIndex(rng, 11),
                       20 + uniformIndex(rng, 11), 22 + uniformIndex(rng, 13)};
      const int k = 1 + uniformIndex(rng, 30);
      motion.predict(full, k);
      motion.predict(windowed, k, w);
      for (int r = 0; r < spec.rows; ++r) {
        for (int c = 0; c < spec.cols; ++c) {
          const bool inside =
              r >= w.row0 + g && r < w.row1 - g && c >= w.col0 + g && c < w.col1 - g;
          const bool in_edge_row =
              (w.row0 == 0 || r >= w.row0 + g) && (w.row1 == spec.rows || r < w.row1 - g);
          const bool in_edge_col =
              (w.col0 == 0 || c >= w.col0 + g) && (w.col1 == spec.cols || c < w.col1 - g);
          if (inside || (in_edge_row && in_edge_col && r >= w.row0 && r < w.row1 && c >= w.col0 &&
                         c < w.col1)) {
            const auto i = static_cast<std::size_t>(r * spec.cols + c);
            ASSERT_NEAR(windowed[i], full[i], 1e-5) << r << "," << c << " reach " << g;
          }
        }
      }
    }
  }
}

TEST(TargetMotion, ForecastFramesEqualWholeMapPredictionNearTheCentre) {
  const PlanningMap map = randomMap(40, 45, 5, 6);
  geometry::Raster<float> roads = roadBand(map.prior.spec());
  for (const MotionConfig& config : motions()) {
    auto motion = std::make_shared<const TargetMotion>(config, map.prior.spec(), roads, 30.0);
    WorldModel world(map.prior, map.obstacle, {});
    world.setMotion(motion);
    world.advanceTo(95.0);  // three steps in
    BeliefForecast forecast;
    const geometry::Cell centre{18, 25};
    const int reach = 6;
    forecast.update(world, 9, centre, reach);
    ASSERT_EQ(forecast.frames(), 9);
    std::vector<float> expected(world.probabilityData(),
                                world.probabilityData() + map.prior.spec().cellCount());
    for (int j = 1; j <= 9; ++j) {
      motion->predict(expected, world.step() + j);
      for (float& p : expected) p = std::min(p, 1.0f);
      const float* f = forecast.frame(j);
      for (int r = centre.row - reach; r <= centre.row + reach; ++r) {
        for (int c = centre.col - reach; c <= centre.col + reach; ++c) {
          const auto i = static_cast<std::size_t>(r * 45 + c);
          ASSERT_NEAR(f[i], expected[i], 1e-5) << "frame " << j;
        }
      }
      const CellShift s = forecast.shift(j);
      EXPECT_EQ(s, motion->driftShift(world.step(), world.step() + j));
    }
    EXPECT_EQ(forecast.frameAt(95.0), 0);
    EXPECT_EQ(forecast.frameAt(95.0 + 5 * 30.0), 5);
    EXPECT_EQ(forecast.frameAt(1e6), 9);
  }
}

TEST(TargetMotion, SimulatedTargetsFollowThePrediction) {
  const geometry::GridSpec spec = makeSpec(15, 15, 300.0);
  const geometry::Raster<float> roads = roadBand(spec);
  for (const MotionConfig& config : motions()) {
    const TargetMotion motion(config, spec, roads, 20.0);
    const geometry::Cell start{7, 7};
    std::vector<float> mass(static_cast<std::size_t>(spec.cellCount()), 0.0f);
    mass[static_cast<std::size_t>(start.row * 15 + start.col)] = 1.0f;
    constexpr int kSteps = 6;
    for (int k = 1; k <= kSteps; ++k) motion.predict(mass, k);
    constexpr int kWalkers = 40000;
    std::vector<double> count(mass.size(), 0.0);
    Rng rng(99);
    int gone = 0;
    for (int w = 0; w < kWalkers; ++w) {
      std::optional<geometry::Cell> at = start;
      for (int k = 1; k <= kSteps && at; ++k) at = motion.move(*at, k, rng);
      if (at) {
        count[static_cast<std::size_t>(at->row * 15 + at->col)] += 1.0;
      } else {
        ++gone;
      }
    }
    // Every cell's share within 5 standard errors of the predicted probability.
    for (std::size_t i = 0; i < mass.size(); ++i) {
      const double p = mass[i];
      const double se = std::sqrt(std::max(p * (1 - p), 1e-6) / kWalkers);
      EXPECT_NEAR(count[i] / kWalkers, p, 5 * se + 1e-4) << "cell " << i;
    }
    const double kept = std::accumulate(mass.begin(), mass.end(), 0.0);
    EXPECT_NEAR(1.0 - static_cast<double>(gone) / kWalkers, kept, 0.01);
  }
}

/// A mission on a map where only cell `target` holds probability.
PlanningMap pointMap(int rows, int cols, geometry::Cell target) {
  PlanningMap map;
  map.prior = geometry::Raster<float>(makeSpec(rows, cols), 0.0f);
  map.obstacle = geometry::Raster<std::uint8_t>(map.prior.spec(), 0);
  map.prior(target) = 1.0f;
  return map;
}

TEST(TargetMotion, SimulatedSearchSeesTheTargetWhereItDrifted) {
  const PlanningMap map = pointMap(5, 9, {2, 1});
  MissionConfig config = smallConfig(1);
  config.target_count = 1;
  config.detection = {1.0, 0.0};
  config.motion.drift = {{0.0, 100.0, 0.0}};  // 1 km cells: one cell east per 10 s step
  config.motion.step_s = 10.0;
  auto motion = std::make_shared<const TargetMotion>(config.motion, map.prior.spec(),
                                                     geometry::Raster<float>{}, 10.0);
  SimulatedSearch truth(map, config, std::nullopt, motion);
  EXPECT_FALSE(truth.report({2, 1}, 2 * 9 + 1, 1, 30.0));  // it has moved on three cells
  EXPECT_TRUE(truth.report({2, 4}, 2 * 9 + 4, 1, 30.0));
  EXPECT_EQ(truth.outcome().targets.at(0).first_detection_s, 30.0);
}

TEST(TargetMotion, CumulativeDetectionProbabilityMatchesAHandComputationOn3x3) {
  // One target in the middle column of a 3 × 3 map, prior 0.5 / 0.25 / 0.25 down the column,
  // drifting one cell east per step. A UAV with a one-cell sensor (P_d = 0.5) looks at the
  // middle cell at t = 0, then at the east column's middle cell after one step.
  PlanningMap map;
  map.prior = geometry::Raster<float>(makeSpec(3, 3), 0.0f);
  map.obstacle = geometry::Raster<std::uint8_t>(map.prior.spec(), 0);
  map.prior(0, 1) = 0.25f;
  map.prior(1, 1) = 0.5f;
  map.prior(2, 1) = 0.25f;
  MissionResult result;
  result.config = smallConfig(1);
  result.config.detection = {0.5, 0.0};
  result.duration_s = 100.0;
  UavResult uav;
  for (const auto& [cell, t] : {std::pair<geometry::Cell, double>{{1, 1}, 0.0}, {{1, 2}, 10.0}}) {
    TrackPoint p;
    p.cell = cell;
    p.heading = 2;
    p.time_s = t;
    uav.track.push_back(p);
  }
  result.uavs = {uav};
  MotionConfig config;
  config.drift = {{0.0, 100.0, 0.0}};
  const TargetMotion motion(config, map.prior.spec(), {}, 10.0);
  FootprintTables tables(FootprintShape{0.0, 0.0}, 1000.0);
  const DetectionOverTime d = detectionOverTime(result, map, tables, nullptr, &motion, true);
  // Frame 1: 0.5·0.5 = 0.25. The target has then moved east: middle-east cell holds 0.25 of
  // the unnormalized posterior (0.5 · (1 − 0.5)); frame 2 detects 0.5 · 0.25 = 0.125.
  // P = 1 − (1 − 0.25)(1 − 0.125/0.75) = 0.375.
  EXPECT_NEAR(d.final_probability, 0.375, 1e-6);
  // E[min(T_d, T)] = 10 s · (1 − 0.25) + 90 s · (1 − 0.375).
  EXPECT_NEAR(d.expected_time_s, 10.0 * 0.75 + 90.0 * 0.625, 1e-4);
  EXPECT_NEAR(d.escaped_mass, 1.0, 1e-6);  // unsearched, the column drifts off by step 2
  // Static: Eq. 9 by hand, 0.25 + 0 (the east column holds nothing).
  const DetectionOverTime s = detectionOverTime(result, map, tables, nullptr, nullptr, true);
  EXPECT_NEAR(s.final_probability, 0.25, 1e-6);
}

/// A plan of `config` on `map`, its tracks scored by P(T) under `truth` motion.
double scoredUnder(const PlanningMap& map, const MissionConfig& config, const MotionConfig& truth) {
  const MissionSetup setup = setUpMission(config, map, "test");
  const MissionResult r = planMission(setup);
  const TargetMotion motion(truth, map.prior.spec(), {}, straightStepS(config, map.prior.spec()));
  FootprintTables tables(setup.footprint, map.prior.spec().cell_size);
  return detectionOverTime(r, map, tables, nullptr, &motion, true).final_probability;
}

TEST(TargetMotion, PlanningOnThePredictedBeliefLeadsADriftingTarget) {
  // A blob drifting east at half the UAVs' speed: planning with the motion must beat planning
  // as if it stood still, both scored under the true motion, on every seed.
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    PlanningMap map = randomMap(24, 40, seed, 1);
    MissionConfig config = smallConfig(2, seed);
    config.duration_steps = 30;
    config.duration_s.reset();
    config.separation_m = 0.0;
    config.sensor_radius_m = 1000.0;
    config.detection = {0.9, 0.0};
    config.simulate = false;
    config.planner.objective = Objective::Pos;
    MotionConfig truth;
    truth.drift = {{0.0, config.speed_mps / 2.0, 0.0}};
    const double as_static = scoredUnder(map, config, truth);
    config.motion = truth;
    const double moving = scoredUnder(map, config, truth);
    EXPECT_GT(moving, as_static) << "seed " << seed;
  }
}

TEST(TargetMotion, ZeroDriftPlansLikeStaticTargets) {
  // The forecast machinery with a motion that moves nothing must not change a plan.
  const PlanningMap map = randomMap(20, 22, 3, 4, 2);
  MissionConfig config = smallConfig(3);
  config.planner.objective = Objective::Reward;
  const MissionResult a = planMission(setUpMission(config, map, "test"));
  config.motion.drift = {{0.0, 0.0, 0.0}};
  const MissionResult b = planMission(setUpMission(config, map, "test"));
  ASSERT_EQ(a.uavs.size(), b.uavs.size());
  for (std::size_t u = 0; u < a.uavs.size(); ++u) {
    ASSERT_EQ(a.uavs[u].track.size(), b.uavs[u].track.size());
    for (std::size_t k = 0; k < a.uavs[u].track.size(); ++k) {
      EXPECT_EQ(a.uavs[u].track[k].cell, b.uavs[u].track[k].cell);
    }
  }
  EXPECT_NEAR(a.metrics.cumulative_detection_probability, a.metrics.discovery_probability, 1e-6);
  EXPECT_NEAR(b.metrics.cumulative_detection_probability, a.metrics.discovery_probability, 1e-6);
}

}  // namespace
}  // namespace deroa::planner::test
