// SPDX-License-Identifier: MIT
#include "deroa/planner/memory_budget.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "deroa/geometry/error.hpp"
#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/planner_registry.hpp"
#include "deroa/planner/portfolio.hpp"
#include "deroa/planner/sensor.hpp"

namespace deroa::planner {

namespace {

constexpr double kGb = 1e9;

std::string gb(double bytes) {
  std::ostringstream s;
  s.precision(bytes < 1e7 ? 2 : 3);
  s << bytes / kGb << " GB";
  return s.str();
}

}  // namespace

double optimizerMemoryBytes(const MissionConfig& config) {
  // PSO keeps positions, velocities and personal bests as doubles (3 × 8 bytes per gene), DE
  // its population and trial as Turns; both a fitness value per individual. The larger counts.
  const double individuals = std::max(1, config.planner.de.population);
  const double genes = individuals * std::max(1, config.planner.horizon);
  return genes * (3.0 * sizeof(double)) + individuals * 2.0 * sizeof(double);
}

PlanningMemory estimatePlanningMemory(const MissionConfig& config, const PlanningMap& map) {
  const geometry::GridSpec& spec = map.prior.spec();
  const double cell = spec.cell_size > 0.0 ? spec.cell_size : 1.0;
  PlanningMemory m;
  m.optimizer = optimizerMemoryBytes(config);

  const FootprintShape shape = footprintShape(config);
  const double a = shape.semi_major_m / cell;
  const double b = shape.semi_minor_m / cell;
  const double footprint_cells = 3.14159265358979 * (a + 1.0) * (b + 1.0) + 1.0;
  m.footprint = kHeadingCount * footprint_cells * sizeof(Offset);

  const double cells = static_cast<double>(spec.rows) * static_cast<double>(spec.cols);
  const double step_s = cell / config.speed_mps;
  const double steps = missionDurationS(config, spec) / step_s + 1.0;
  const double uavs = std::max(1, config.uav_count);
  // Track point, timed point, shared plan pose, neighbour copy: about 128 bytes per step.
  m.tracks = uavs * steps * 128.0;
  if (config.occlusion && map.line_of_sight) {
    const double side = 2.0 * (std::ceil(std::max(a, b)) + 2.0) + 1.0;
    m.visibility = std::min(cells, uavs * steps) * side * side / 4.0;
  }
  // Prior and posterior (double), looks, blocked, reward stamps, targets, draw weights.
  m.grid = cells * 48.0;
  return m;
}

void checkPlanningMemory(const MissionConfig& config, const PlanningMap& map,
                         const std::string& source, int parallel_runs) {
  const PlanningMemory m = estimatePlanningMemory(config, map);
  const bool portfolio =
      plannerEntry(config.planner.kind).portfolio && portfolioKinds(config).size() > 1;
  const int missions = portfolio ? kPortfolioMissionsInMemory : 1;
  const double runs = std::max(1, parallel_runs);
  const double total = m.total() * runs * missions;
  const double budget = config.limits.max_memory_gb * kGb;
  if (total <= budget) return;
  struct Part {
    double bytes;
    const char* what;
  };
  const Part parts[] = {
      {m.optimizer, "the optimizer population (planner.population × planner.horizon)"},
      {m.footprint, "the sensor footprint tables (sensor footprint radius / map cell size)"},
      {m.visibility, "the terrain occlusion memo (footprint size × cells flown)"},
      {m.tracks, "the tracks (fleet.count × mission steps)"},
      {m.grid, "the per-cell planning state (map size)"}};
  const Part& top =
      *std::max_element(std::begin(parts), std::end(parts),
                        [](const Part& x, const Part& y) { return x.bytes < y.bytes; });
  std::ostringstream s;
  s << "planning needs an estimated " << gb(total);
  if (runs > 1) s << " (" << runs << " runs at once)";
  if (portfolio) {
    s << " (planner auto holds " << missions << " missions at once: two being planned and the "
      << "best so far)";
  }
  s << ", mostly " << top.what << ": " << gb(top.bytes) << ", over the memory budget of "
    << gb(budget) << " (limits.max_memory_gb); make the mission smaller or raise the limit";
  throw InputError(source, s.str());
}

}  // namespace deroa::planner
