// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "deroa/geometry/grid_spec.hpp"
#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/mission_result.hpp"
#include "deroa/planner/sensor.hpp"

namespace deroa::planner {

/// Where, when and in what state a UAV begins the planned part of its mission: its take-off
/// (a plan), or its last reported state (a re-plan from flown tracks, `deroa update`).
struct UavStart {
  Pose pose;                              ///< cell, heading and mission time
  UavStatus status = UavStatus::Working;  ///< Faulty (lost) or Landed: not planned
  std::optional<double> status_time_s;    ///< when it was lost or landed [s]
};

/// A mission checked against its map, once, with what follows from the pair. The coordinator
/// and the experiment runner take it as given; nothing downstream checks the config again.
struct MissionSetup {
  MissionConfig config;
  const PlanningMap* map = nullptr;  ///< outlives the setup
  std::string source;                ///< names the mission in messages (its mission.yaml)
  /// Start cell of each UAV (index = id − 1): `fleet.starts` as given, or spread from the base
  /// position (map centre when unset): free cells with 3 free on-map cells straight ahead
  /// along the start heading, in order of distance from the base (ties: row, then col), each
  /// at least d_1 from the cells already chosen (d_1 = 0: all UAVs of a base on its nearest).
  std::vector<geometry::Cell> starts;
  /// For the CLI to print, "" when all is as expected: with automatic starts, the base lies in
  /// an obstacle cell, or the first UAV starts more than max(d_1, 2 cells) from it because no
  /// nearer cell has free cells straight ahead (how far [km] and where).
  std::string start_note;
  /// Per UAV (index = id − 1) for a re-plan: where it is and whether it still flies. Empty for
  /// a plan: every UAV takes off from `starts` at t = 0 with fleet.start_heading. A re-planned
  /// UAV's first frame is not observed again (its last report already was).
  std::vector<UavStart> initial;
  /// A re-plan: looks per cell made before it (the flown looks). Those cells count as seen for
  /// the planner's unseen-cell terms; the plan's look counts and metrics stay its own. Empty
  /// for a plan.
  geometry::Raster<std::int32_t> earlier_looks;
  double duration_s = 0.0;   ///< mission time T [s]
  FootprintShape footprint;  ///< the sensor footprint on this map (footprintShape(config, map))
  /// Per group (fleet.groups; one without), its vehicles' footprint on this map.
  std::vector<FootprintShape> footprints;
  /// Where each UAV takes off and, with fleet.return_to_base, lands (index = id − 1): the start
  /// cells of the plan, also for a re-plan.
  std::vector<geometry::Cell> homes;
  /// How targets move on this map (targets.motion); static when not given.
  std::shared_ptr<const TargetMotion> motion;
  /// The motion's time step the map's prior stands at: 0 for a plan; for a re-plan the step of
  /// the update's time (the flown looks were applied to the map predicted up to then).
  int belief_step = 0;
};

/// targets.motion on `map`: a drift that crosses the map in one time step is refused (the
/// prediction would drop everything at once), road motion needs road cells in the map's
/// road_buffer band. @throws InputError naming `source` and the key.
std::shared_ptr<const TargetMotion> targetMotion(const MissionConfig& config,
                                                 const PlanningMap& map, const std::string& source);

/// targets.last_known: replaces map.prior by the belief at t = 0 of one target seen at the
/// position `before_start` earlier and moving by targets.motion since (the first drift row's
/// velocity before the mission): a point mass at its cell, predicted through those time steps,
/// 0 in obstacle cells. Leaves the map as it is without last_known.
/// @throws InputError naming `source` and the key when the position is off the map.
void applyLastKnown(PlanningMap& map, const MissionConfig& config, const std::string& source);

/// Checks `config` (validateConfig) and the mission against `map` — the map itself (equal
/// specs, p ∈ [0,1] without NaN, an enterable cell), start cells on the map, not in
/// obstacles, at least d_1 apart and with a feasible first step, the base position on the
/// map, duration (minutes or steps) within the endurance, an AMSL altitude above the highest
/// enterable ground + terrain_margin_m, with more than one UAV d_2 ≥ d_1 + 2·√2·steps_per_cycle
/// ·cell (so two UAVs out of communication range cannot close to d_1 within one executed
/// cycle), enough start cells, and the memory budget of `parallel_runs` such missions at once
/// (checkPlanningMemory; the map's line of sight must be attached first, its memo counts).
/// @throws InputError naming `source` and the key.
MissionSetup setUpMission(const MissionConfig& config, const PlanningMap& map,
                          const std::string& source, int parallel_runs = 1);

/// The same checks of `config` and `map` for a re-plan from reported states `initial` (one per
/// UAV of config.uav_count) after `earlier_looks` (empty, or on the map's grid): the states replace
/// the start cells, so fleet.starts and the start placement are not used; states on the map are
/// required, and what a plan would refuse — a working UAV in an obstacle cell or closer than d_1 to
/// another — goes into start_note.
/// @throws InputError naming `source` as setUpMission, or a state off the map or the mission.
MissionSetup setUpReplan(const MissionConfig& config, const PlanningMap& map,
                         const std::string& source, std::vector<UavStart> initial,
                         const geometry::Raster<std::int32_t>& earlier_looks,
                         double belief_time_s = 0.0);

}  // namespace deroa::planner
