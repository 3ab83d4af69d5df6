// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>

#include "deroa/feedback/flight_history.hpp"
#include "deroa/geometry/terrain.hpp"
#include "deroa/mapbuild/bundle.hpp"
#include "deroa/planner/mission_document.hpp"
#include "deroa/planner/sensor.hpp"
#include "deroa/planner/visibility.hpp"

namespace deroa::cli {

/// A mission folder with what `update` and `fly` need to go on from it.
struct LoadedMission {
  std::string dir;
  planner::MissionDocument plan;  ///< its mission.json (and map.json, metrics.json)
  /// Its mission.yaml with the seed, planner and observation model the folder was planned with.
  planner::MissionConfig config;
  std::string yaml_text;     ///< mission.yaml as kept in the folder
  std::string yaml_source;   ///< its path, for messages
  std::string bundle_path;   ///< the map bundle: --map, or the one mission.json names
  planner::PlanningMap map;  ///< the bundle's map, its own prior, terrain attached
  std::shared_ptr<const geometry::TerrainModel> terrain;
  feedback::MissionClock clock;  ///< from mission.start_time
};

/// Reads the folder, its mission.yaml and the bundle (`map_override` when not empty).
/// @throws InputError naming the folder or file: not a mission folder, no mission.yaml (a
///         folder of an older deroa), a bundle that is missing or whose grid is not the mission's.
LoadedMission loadMission(const std::string& dir, const std::string& map_override);

/// A time option: minutes since the mission start ("12.5"), or ISO 8601 with a zone (which
/// needs mission.start_time); returned as mission time [s].
/// @throws InputError naming `option`.
double missionTime(const std::string& text, const feedback::MissionClock& clock,
                   const std::string& option);

/// The mission's sensor on its map: a geometry-only world model, footprint tables and terrain
/// line of sight, as the planner's coordinator builds them.
class SensorContext {
 public:
  explicit SensorContext(const LoadedMission& mission);
  feedback::UpdateContext context() const;
  const planner::WorldModel& world() const { return world_; }
  /// The footprint tables of UAV `uav_id`'s vehicle.
  const planner::FootprintTables& tables(int uav_id) const;
  const planner::VisibilityCache* visibility() const { return visibility_.get(); }

 private:
  const LoadedMission& mission_;
  planner::WorldModel world_;
  std::vector<planner::FootprintTables> tables_;  ///< per group
  std::vector<int> group_of_uav_;                 ///< index id − 1
  std::unique_ptr<planner::VisibilityCache> visibility_;
  std::shared_ptr<const planner::TargetMotion> motion_;
  double duration_s_ = 0.0;
};

}  // namespace deroa::cli
