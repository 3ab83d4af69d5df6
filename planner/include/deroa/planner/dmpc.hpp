// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/mission_result.hpp"
#include "deroa/planner/mission_setup.hpp"
#include "deroa/planner/search_simulation.hpp"

namespace deroa::planner {

/// Progress of a running mission, reported now and then (never from another thread).
struct Progress {
  double time_s = 0.0;      ///< earliest clock among the flying UAVs [s]
  double duration_s = 0.0;  ///< mission time T [s]
  int working_uavs = 0;     ///< UAVs still flying
};
using ProgressCallback = std::function<void(const Progress&)>;

/// The DMPC rolling-horizon coordinator (section 3.2) and its sensing loop.
///
/// Each UAV keeps its own clock (diagonal steps take √2 longer). The UAV with the earliest
/// clock plans next (ties: lower id) — an event-driven form of the control cycle in which every
/// working UAV optimizes its L-step plan by DE given the latest shared plans of the UAVs
/// within d_2 of it, flies `steps_per_cycle` steps of it, observes a frame at every cell it
/// reaches (Bayes updates of the shared map), and shares the rest of its plan. See
/// planner/README.md for why this guarantees d_1 at equal times. The reports of every frame come
/// from `observations` (a simulated ground truth, or what was reported).
class DmpcCoordinator {
 public:
  /// Both must outlive the coordinator.
  DmpcCoordinator(const MissionSetup& setup, ObservationSource& observations);
  ~DmpcCoordinator();
  DmpcCoordinator(const DmpcCoordinator&) = delete;
  DmpcCoordinator& operator=(const DmpcCoordinator&) = delete;

  /// Runs the whole mission. Deterministic given config.seed and the observations.
  MissionResult run(const ProgressCallback& progress = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace deroa::planner
