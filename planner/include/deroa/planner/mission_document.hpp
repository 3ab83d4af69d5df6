// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "deroa/geometry/grid_spec.hpp"
#include "deroa/geometry/polygon.hpp"
#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/mission_result.hpp"

namespace deroa::planner {

/// The vehicles of one group of a mixed fleet, as the exports use them.
struct GroupSummary {
  std::string name;
  std::optional<VehicleType> vehicle;  ///< unset: the mission does not say
  double speed_mps = 0.0;              ///< cruise speed [m/s]
  double altitude_m = 0.0;             ///< flight altitude [m]
};

/// What the readers of a mission use of its scenario (the whole is MissionDocument::scenario).
struct ScenarioSummary {
  std::optional<VehicleType> vehicle;  ///< the fleet's (without groups); unset: not stated
  bool return_to_base = false;
  /// Per group (UavResult::group); empty without groups (then the fields here hold).
  std::vector<GroupSummary> groups;
  double altitude_m = 0.0;  ///< planned flight altitude h [m]
  AltitudeReference altitude_reference = AltitudeReference::Agl;
  double speed_mps = 0.0;   ///< cruise speed [m/s]
  double duration_s = 0.0;  ///< mission time T [s]
  std::uint64_t seed = 0;
  double max_climb_deg = 12.0;            ///< steepest leg the vehicle flies [deg], 90 = no limit
  std::optional<std::string> start_time;  ///< mission.start_time (ISO 8601), when set
};

/// A planned mission as its folder holds it: mission.json (grid, scenario, each UAV's status,
/// cell track and simplified waypoints, the simulated targets) and map.json (the map CRS, the
/// grid and the obstacle polygons, so that the mission exports without its bundle). This module
/// owns both files: it writes them, and reads them back checked.
/// The vehicle UAV `u` is: its group's, or the fleet's.
GroupSummary vehicleOf(const ScenarioSummary& summary, const UavResult& u);

struct MissionDocument {
  std::string source;       ///< the mission folder, for messages
  geometry::GridSpec spec;  ///< grid and map CRS (WKT)
  std::string bundle;       ///< the map bundle it was planned on, as given to deroa plan
  std::vector<geometry::Polygon> obstacles;  ///< the bundle's obstacle polygons [m, map CRS]
  /// The bundle's search-area polygons [m, map CRS]; empty = the whole map.
  std::vector<geometry::Polygon> search_area;
  ScenarioSummary summary;
  nlohmann::json scenario;  ///< mission.json's "scenario", all of it
  std::vector<UavResult> uavs;
  std::vector<TargetResult> targets;
  /// Eq. 9 for the fleet, from metrics.json (absent in a folder without it).
  std::optional<double> fleet_discovery_probability;
};

/// The document of a mission just planned on a map whose obstacle polygons are `obstacles`
/// and search area `search_area` (result.spec carries the CRS), planned on the bundle
/// `bundle`, in folder `source`.
MissionDocument missionDocument(const MissionResult& result,
                                const std::vector<geometry::Polygon>& obstacles,
                                const std::string& bundle, const std::string& source,
                                const std::vector<geometry::Polygon>& search_area = {});

/// mission.json and map.json. Times to 1 ms and coordinates to 1 mm, so the text does not
/// depend on last-bit noise; reading and writing again gives the same bytes.
nlohmann::json missionJson(const MissionDocument& doc);
nlohmann::json mapJson(const MissionDocument& doc);

/// The two files as `deroa plan` writes them (name, text).
std::vector<std::pair<std::string, std::string>> missionFiles(const MissionDocument& doc);

/// Reads the parsed mission.json and map.json of folder `source` (and metrics.json, may be
/// null), strictly: every key the document needs, with its type; the grids of both files
/// equal; obstacle polygons valid; UAV ids unique and ≥ 1; each UAV's track on the map at cell
/// centres, one step to a neighbouring cell at a time along its heading, times increasing
/// within [0, T]; every waypoint on the map inside its cell, at the track point it names (cell,
/// position, time) or — terrain-following ones — on the leg between the track waypoints around
/// it, times increasing, the first and last at the track's ends.
/// @throws InputError naming the file, the key path, and the UAV and point where one is wrong.
MissionDocument readMissionDocument(const nlohmann::json& mission, const nlohmann::json& map,
                                    const nlohmann::json* metrics, const std::string& source);

/// A JSON file of a mission folder (mission.json, map.json, metrics.json), parsed.
/// @throws InputError naming the file when it is missing, not a file, unreadable or not JSON.
nlohmann::json readJsonFile(const std::filesystem::path& file);

/// The same from a mission folder written by `deroa plan` (metrics.json optional).
/// @throws InputError naming the folder or file when it is missing or not valid JSON.
MissionDocument loadMissionFolder(const std::filesystem::path& dir);

}  // namespace deroa::planner
