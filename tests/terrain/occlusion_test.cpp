// SPDX-License-Identifier: MIT
// Terrain occlusion in the planner: the visibility cache, flat terrain changes nothing, and on a
// real DEM coverage with occlusion never exceeds coverage without it for the same plan.
#include <chrono>
#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "deroa/mapbuild/layer_reader.hpp"
#include "deroa/planner/metrics.hpp"
#include "deroa/planner/planner.hpp"
#include "deroa/planner/visibility.hpp"

#include "terrain_visibility.hpp"
#include "test_support.hpp"

namespace deroa::planner {
namespace {

namespace fs = std::filesystem;
using geometry::Cell;
using geometry::GridSpec;
using geometry::Raster;

struct CountingSight final : LineOfSight {
  mutable std::map<std::pair<int, int>, int> calls;
  int cols = 1;
  bool visible(Cell uav, Cell target) const override {
    ++calls[{uav.row * cols + uav.col, target.row * cols + target.col}];
    return (uav.row * 7 + target.col * 3 + target.row) % 5 != 0;
  }
};

TEST(OcclusionCache, AsksEachPairOnceAndAnswersLikeItsSource) {
  GridSpec spec;
  spec.rows = 30;
  spec.cols = 30;
  spec.cell_size = 100;
  auto source = std::make_shared<CountingSight>();
  source->cols = spec.cols;
  VisibilityCache cache(source, spec, 4);
  std::mt19937_64 rng(1);
  for (int k = 0; k < 20000; ++k) {
    const Cell u{test::uniformInt(rng, 0, 29), test::uniformInt(rng, 0, 29)};
    const Cell t{u.row + test::uniformInt(rng, -4, 4), u.col + test::uniformInt(rng, -4, 4)};
    const CountingSight plain;
    if (k % 2 == 0) {
      ASSERT_EQ(cache.visible(u, t), plain.visible(u, t));
    } else {  // the footprint loops' way: one view per UAV cell, memo index given
      VisibilityCache::From sight = cache.from(u);
      ASSERT_EQ(sight.visible(t, cache.memoIndex(t.row - u.row, t.col - u.col)),
                plain.visible(u, t));
      ASSERT_EQ(sight.visible(t), plain.visible(u, t));
    }
  }
  for (const auto& [pair, n] : source->calls) ASSERT_EQ(n, 1);
  EXPECT_EQ(cache.rayCasts(), static_cast<std::int64_t>(source->calls.size()));
  EXPECT_LT(cache.rayCasts(), cache.queries());
}

// Targets beyond the memo's reach and UAV cells off the grid are asked of the source each time.
TEST(OcclusionCache, BeyondReachAndOffTheGridGoToTheSourceEveryTime) {
  GridSpec spec;
  spec.rows = 10;
  spec.cols = 10;
  spec.cell_size = 100;
  auto source = std::make_shared<CountingSight>();
  source->cols = spec.cols;
  VisibilityCache cache(source, spec, 2);
  EXPECT_EQ(cache.memoIndex(3, 0), -1);
  EXPECT_EQ(cache.memoIndex(-2, 2), 4);
  const CountingSight plain;
  for (int k = 0; k < 3; ++k) {
    VisibilityCache::From sight = cache.from({5, 5});
    EXPECT_EQ(sight.visible({9, 5}), plain.visible({5, 5}, {9, 5}));
    VisibilityCache::From outside = cache.from({-1, 5});
    EXPECT_EQ(outside.visible({0, 5}), plain.visible({-1, 5}, {0, 5}));
  }
  EXPECT_EQ(cache.rayCasts(), 6);
  EXPECT_EQ(cache.queries(), 6);
}

MissionConfig smallMission(int uavs, double minutes, double altitude_m) {
  MissionConfig c;
  c.uav_count = uavs;
  c.speed_mps = 15.0;
  c.altitude_m = altitude_m;
  c.half_angle_deg = 60.0;
  c.endurance_s = 3600.0;
  c.duration_s = minutes * 60.0;
  c.separation_m = 150.0;
  c.comm_range_m = 5000.0;
  c.target_count = 5;
  c.planner.horizon = 6;
  c.planner.de.population = 12;
  c.planner.de.generations = 10;
  c.seed = 3;
  return c;
}

// Coverage of tracks replayed frame by frame, with or without line of sight.
struct Replay {
  int covered = 0;
  double discovery = 0.0;
  Raster<std::int32_t> looks;
};
Replay replay(const MissionResult& r, const PlanningMap& map, const LineOfSight* vis) {
  const FootprintTables tables(r.footprint, map.prior.spec().cell_size);
  Replay out;
  out.looks = Raster<std::int32_t>(map.prior.spec(), 0);
  for (const auto& u : r.uavs) {
    for (const auto& p : u.track) {
      for (const int i : frameCells(tables, map.obstacle, p.cell, p.heading, vis)) {
        ++out.looks(i / map.prior.cols(), i % map.prior.cols());
      }
    }
  }
  out.covered = cv::countNonZero(out.looks.mat());
  out.discovery = discoveryProbability(map.prior, map.obstacle, out.looks, r.config.detection.p_d);
  return out;
}

PlanningMap plainMap(const GridSpec& spec) {
  PlanningMap map;
  map.prior = Raster<float>(spec, 0.0F);
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      map.prior(r, c) = static_cast<float>(0.5 + 0.4 * std::sin(r / 9.0) * std::cos(c / 11.0));
    }
  }
  map.obstacle = Raster<std::uint8_t>(spec, 0);
  return map;
}

TEST(OcclusionPlanner, FlatTerrainChangesNothing) {
  GridSpec spec;
  spec.origin = {400000, 4700000};
  spec.cell_size = 100;
  spec.rows = 60;
  spec.cols = 60;
  PlanningMap map = plainMap(spec);
  const MissionConfig cfg = smallMission(3, 15, 200);
  const MissionResult plain = planMission(map, cfg);
  GridSpec tspec = spec;
  tspec.cell_size = 50;
  tspec.rows = tspec.cols = 120;
  auto terrain = std::make_shared<const geometry::TerrainModel>(
      geometry::TerrainModel::build(Raster<float>(tspec, 700.0F), {}, 1LL << 30, "flat"));
  map.line_of_sight = std::make_shared<cli::TerrainLineOfSight>(
      terrain, spec, map.elevation, cfg.altitude_m, cfg.altitude_reference);
  const MissionResult occluded = planMission(map, cfg);
  EXPECT_TRUE(occluded.metrics.occlusion_modelled);
  EXPECT_FALSE(plain.metrics.occlusion_modelled);
  EXPECT_EQ(occluded.metrics.hidden_frame_cells, 0);
  EXPECT_EQ(occluded.metrics.covered_cells, plain.metrics.covered_cells);
  EXPECT_DOUBLE_EQ(occluded.metrics.discovery_probability, plain.metrics.discovery_probability);
  ASSERT_EQ(occluded.uavs.size(), plain.uavs.size());
  for (std::size_t i = 0; i < plain.uavs.size(); ++i) {
    EXPECT_EQ(occluded.uavs[i].track.size(), plain.uavs[i].track.size());
  }
  MissionConfig off = cfg;
  off.occlusion = false;
  EXPECT_FALSE(planMission(map, off).metrics.occlusion_modelled);
}

TEST(OcclusionRealDem, CoverageWithOcclusionIsNeverAboveWithoutForTheSamePlan) {
  const fs::path dem = fs::path(DEROA_SHARED_DATA) / "andorra" / "dem.tif";
  if (!fs::exists(dem)) {
    GTEST_SKIP() << "real DEM " << dem << " is absent (../shared/data); skipping";
  }
  GridSpec spec;
  spec.crs_wkt = mapbuild::layerExtent(dem, "").crs_wkt;
  spec.origin = {371000, 4716000};
  spec.cell_size = 100;
  spec.rows = spec.cols = 180;  // 18 km × 18 km around Andorra la Vella
  PlanningMap map = plainMap(spec);
  map.elevation = mapbuild::readRasterOnGrid(dem, 1, spec, mapbuild::Resampling::Average);
  GridSpec tspec = spec;
  tspec.cell_size = 50;
  tspec.rows = tspec.cols = 360;
  const auto t0 = std::chrono::steady_clock::now();
  auto terrain = std::make_shared<const geometry::TerrainModel>(geometry::TerrainModel::build(
      mapbuild::readRasterOnGrid(dem, 1, tspec, mapbuild::Resampling::Bilinear), {}, 1LL << 31,
      dem.string()));
  const double build_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  for (const double altitude : {120.0, 400.0}) {
    MissionConfig cfg = smallMission(3, 30, altitude);
    cfg.bases = {Eigen::Vector2d(380500, 4707000)};
    const auto los = std::make_shared<cli::TerrainLineOfSight>(
        terrain, spec, map.elevation, cfg.altitude_m, cfg.altitude_reference);
    // The same plan (no occlusion while planning), replayed with and without line of sight.
    const MissionResult plain = planMission(map, cfg);
    const Replay seen_all = replay(plain, map, nullptr);
    const Replay seen_visible = replay(plain, map, los.get());
    EXPECT_EQ(seen_all.covered, plain.metrics.covered_cells);
    EXPECT_LE(seen_visible.covered, seen_all.covered);
    EXPECT_LE(seen_visible.discovery, seen_all.discovery + 1e-12);
    for (int r = 0; r < spec.rows; ++r) {
      for (int c = 0; c < spec.cols; ++c) ASSERT_LE(seen_visible.looks(r, c), seen_all.looks(r, c));
    }
    // A plan made with occlusion: its metrics count what was visible, never more than its frames.
    PlanningMap occluded_map = map;
    occluded_map.line_of_sight = los;
    const MissionResult occluded = planMission(occluded_map, cfg);
    ASSERT_TRUE(occluded.metrics.occlusion_modelled);
    const Replay own_all = replay(occluded, map, nullptr);
    const Replay own_visible = replay(occluded, map, los.get());
    EXPECT_EQ(occluded.metrics.covered_cells, own_visible.covered);
    EXPECT_LE(occluded.metrics.covered_cells, own_all.covered);
    EXPECT_LE(occluded.metrics.discovery_probability, own_all.discovery + 1e-12);
    EXPECT_GT(occluded.metrics.hidden_frame_cells, 0);
    std::cout << "[ info ] Andorra DEM, " << altitude << " m AGL: same plan covers "
              << seen_all.covered << " cells without occlusion, " << seen_visible.covered
              << " visible; planned with occlusion: " << occluded.metrics.covered_cells
              << " visible of " << own_all.covered << " in footprints, "
              << 100.0 * occluded.metrics.hidden_frame_cells /
                     std::max<std::int64_t>(1, occluded.metrics.frame_cells)
              << " % of frame cells hidden; mission " << plain.metrics.timing.mission_ms
              << " ms vs " << occluded.metrics.timing.mission_ms << " ms ("
              << occluded.metrics.visibility_rays << " rays); terrain build " << build_ms << " ms, "
              << terrain->nodeCount() << " nodes\n";
  }
}

}  // namespace
}  // namespace deroa::planner
