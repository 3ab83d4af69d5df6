// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/mission_result.hpp"

namespace deroa::planner {

/// Progress of a running mission, reported now and then (never from another thread).
struct Progress {
  double time_s = 0.0;      ///< earliest clock among the flying UAVs [s]
  double duration_s = 0.0;  ///< mission time T [s]
  int working_uavs = 0;     ///< UAVs still flying
};
using ProgressCallback = std::function<void(const Progress&)>;

/// Checks a config against a map: the map itself (equal specs, p ∈ [0,1] without NaN), start
/// cells on the map, not in obstacles, at least d_1 apart and with a feasible first step, the
/// base position on the map, duration (minutes or steps) within the endurance, an AMSL altitude
/// above the highest enterable ground + terrain_margin_m, and, with more than one UAV,
/// d_2 ≥ d_1 + 2·√2·steps_per_cycle·cell (so two UAVs out of communication range cannot close
/// to d_1 within one executed cycle), and
/// the memory budget of `parallel_runs` such missions at once (checkPlanningMemory; the map's
/// line of sight must be attached first, its memo counts). Throws InputError naming `source`
/// and the key.
void validateMission(const MissionConfig& config,
                     const PlanningMap& map,
                     const std::string& source,
                     int parallel_runs = 1);

/// The start cells: `fleet.starts` as given (validateMission checks them), or spread from the
/// base position (map centre when unset): free cells with 3 free on-map cells straight ahead
/// along the start heading, in order of distance from the base (ties: row, then col), each at
/// least d_1 from the cells already chosen. Throws InputError when not enough cells exist.
std::vector<geometry::Cell> startCells(const MissionConfig& config,
                                       const PlanningMap& map,
                                       const std::string& source);

/// The DMPC rolling-horizon coordinator (section 3.2) with the simulated sensing loop.
///
/// Each UAV keeps its own clock (diagonal steps take √2 longer). The UAV with the earliest
/// clock plans next (ties: lower id) — an event-driven form of the control cycle in which every
/// working UAV optimizes its L-step plan by DE given the latest shared plans of the UAVs
/// within d_2 of it, flies `steps_per_cycle` steps of it, observes a frame at every cell it
/// reaches (Bayes updates of the shared map), and shares the rest of its plan. See
/// planner/README.md for why this guarantees d_1 at equal times.
class DmpcCoordinator {
 public:
  DmpcCoordinator(const PlanningMap& map, const MissionConfig& config);
  ~DmpcCoordinator();
  DmpcCoordinator(const DmpcCoordinator&) = delete;
  DmpcCoordinator& operator=(const DmpcCoordinator&) = delete;

  /// Runs the whole mission. Deterministic given config.seed.
  MissionResult run(const ProgressCallback& progress = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deroa::planner
