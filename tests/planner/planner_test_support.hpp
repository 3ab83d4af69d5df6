// SPDX-License-Identifier: MIT
// Synthetic maps and configs for the planner tests (no files needed).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "deroa/geometry/error.hpp"
#include "deroa/geometry/grid_spec.hpp"
#include "deroa/geometry/polygon.hpp"
#include "deroa/geometry/raster.hpp"
#include "deroa/planner/dmpc.hpp"
#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/mission_document.hpp"
#include "deroa/planner/mission_result.hpp"
#include "deroa/planner/mission_setup.hpp"
#include "deroa/planner/reward.hpp"
#include "deroa/planner/rng.hpp"
#include "deroa/planner/turn_planner.hpp"

namespace deroa::planner::test {

inline geometry::GridSpec makeSpec(int rows, int cols, double cell_size = 1000.0) {
  geometry::GridSpec spec;
  spec.rows = rows;
  spec.cols = cols;
  spec.cell_size = cell_size;
  spec.origin = {500000.0, 4000000.0 + rows * cell_size};
  return spec;
}

/// A map with `blobs` Gaussian hills of probability (peaks up to ~0.95) and, when
/// `obstacle_boxes` > 0, that many rectangular no-fly boxes (mask cells + a polygon lying
/// strictly inside those cells).
inline PlanningMap randomMap(int rows, int cols, std::uint64_t seed, int blobs = 5,
                             int obstacle_boxes = 0, double cell_size = 1000.0) {
  const geometry::GridSpec spec = makeSpec(rows, cols, cell_size);
  PlanningMap map;
  map.prior = geometry::Raster<float>(spec, 0.02F);
  map.obstacle = geometry::Raster<std::uint8_t>(spec, 0);
  Rng rng(seed);
  for (int b = 0; b < blobs; ++b) {
    const double r0 = uniform01(rng) * rows;
    const double c0 = uniform01(rng) * cols;
    const double sigma = 1.0 + uniform01(rng) * 0.15 * std::max(rows, cols);
    const double peak = 0.4 + 0.55 * uniform01(rng);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const double d2 = (r - r0) * (r - r0) + (c - c0) * (c - c0);
        const double v = peak * std::exp(-d2 / (2.0 * sigma * sigma));
        map.prior(r, c) = static_cast<float>(std::max<double>(map.prior(r, c), v));
      }
    }
  }
  for (int k = 0; k < obstacle_boxes; ++k) {
    const int h = 1 + uniformIndex(rng, std::max(1, rows / 6));
    const int w = 1 + uniformIndex(rng, std::max(1, cols / 6));
    const int r0 = uniformIndex(rng, std::max(1, rows - h));
    const int c0 = uniformIndex(rng, std::max(1, cols - w));
    for (int r = r0; r < r0 + h; ++r) {
      for (int c = c0; c < c0 + w; ++c) {
        map.obstacle(r, c) = 1;
        map.prior(r, c) = 0.0F;
      }
    }
    const double inset = 1.0;  // [m], keeps the polygon inside the masked cells
    const double x0 = spec.origin.x() + c0 * cell_size + inset;
    const double x1 = spec.origin.x() + (c0 + w) * cell_size - inset;
    const double y1 = spec.origin.y() - r0 * cell_size - inset;
    const double y0 = spec.origin.y() - (r0 + h) * cell_size + inset;
    geometry::Polygon poly;
    poly.outer = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    map.obstacles.push_back(poly);
  }
  return map;
}

/// A small, fast mission on 1 km cells.
inline MissionConfig smallConfig(int uavs = 4, std::uint64_t seed = 1) {
  MissionConfig c;
  c.uav_count = uavs;
  c.sensor_radius_m = 1500.0;
  c.duration_s = 60.0 * 60.0;
  c.separation_m = 1500.0;
  c.comm_range_m = 20000.0;
  c.simulate = true;  // targets and random reports, as the experiments fly
  c.target_count = 5;
  c.planner.horizon = 6;
  c.planner.de.population = 10;
  c.planner.de.generations = 8;
  c.seed = seed;
  return c;
}

/// setUpMission's message for `c` on `map` (source "m.yaml"), or "" when it accepts.
inline std::string validationError(const MissionConfig& c, const PlanningMap& map) {
  try {
    setUpMission(c, map, "m.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// What the DMPC loop hands a planner of `cfg` on `map` (the starts of setUpMission), for
/// building one directly.
inline PlannerSetup plannerSetup(const PlanningMap& map, const WorldModel& world,
                                 const FootprintTables& tables, const MissionConfig& cfg) {
  PlannerSetup setup;
  setup.map = &map;
  setup.world = &world;
  setup.tables = &tables;
  setup.config = &cfg;
  setup.starts = setUpMission(cfg, map, "test").starts;
  return setup;
}

/// A reward evaluator over `world` for tests of single steps and short plans: a 500 m footprint
/// on 1 km cells, horizon 4, no mission end, no separation.
struct StepEvaluator {
  explicit StepEvaluator(const WorldModel& world)
      : tables({500, 500}, 1000.0), evaluator(world, tables, params()) {}
  static RewardParams params() {
    RewardParams rp;
    rp.horizon = 4;
    rp.end_time_s = 1e9;
    return rp;
  }
  FootprintTables tables;
  RewardEvaluator evaluator;
};

/// Every UAV's track cells, one UAV after the other.
inline std::vector<geometry::Cell> trackCells(const MissionResult& r) {
  std::vector<geometry::Cell> cells;
  for (const UavResult& u : r.uavs) {
    for (const TrackPoint& p : u.track) cells.push_back(p.cell);
  }
  return cells;
}

/// mission.json of a planned result (no obstacles, no bundle).
inline nlohmann::json missionJsonOf(const MissionResult& r) {
  return missionJson(missionDocument(r, {}, "", ""));
}

}  // namespace deroa::planner::test
