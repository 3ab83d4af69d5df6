// SPDX-License-Identifier: MIT
// The planner's memory budget (mission.yaml `limits:`): estimates made before anything large is
// allocated, so that a mission too big for the machine is refused with the estimate instead of
// running out of memory or computing footprint tables for hours.
#pragma once

#include <string>

#include "deroa/geometry/grid_spec.hpp"
#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/mission_result.hpp"

namespace deroa::planner {

/// Estimated peak memory of planning one mission, by part [bytes]. Upper estimates: each part
/// counts the largest structure of its kind the run can build.
struct PlanningMemory {
  double optimizer = 0.0;  ///< DE/PSO population: population × horizon genes (+ velocities)
  double footprint = 0.0;  ///< FootprintTables: 8 heading tables of ≈ π·(a/c + 1)·(b/c + 1) cells
  double visibility = 0.0;  ///< terrain occlusion memo: (2·reach + 1)² / 4 bytes per UAV cell
  double tracks = 0.0;      ///< per UAV: one track point per step of the mission
  double grid = 0.0;        ///< per-cell state (world model, reward stamps, targets)
  double total() const { return optimizer + footprint + visibility + tracks + grid; }
};

/// The map-independent part (the optimizer population): what validateConfig checks.
double optimizerMemoryBytes(const MissionConfig& config);

/// Every part on `map` (its grid; its line of sight, when set and config.occlusion is on).
PlanningMemory estimatePlanningMemory(const MissionConfig& config, const PlanningMap& map);

/// Throws InputError naming `source`, the largest part with its keys, the estimate and
/// limits.max_memory_gb when `parallel_runs` missions at once (experiments) would exceed it.
void checkPlanningMemory(const MissionConfig& config, const PlanningMap& map,
                         const std::string& source, int parallel_runs = 1);

}  // namespace deroa::planner
