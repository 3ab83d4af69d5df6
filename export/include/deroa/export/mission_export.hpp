// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deroa/geometry/grid_spec.hpp"
#include "deroa/geometry/polygon.hpp"
#include "deroa/planner/mission_document.hpp"

namespace deroa::exporter {

enum class Firmware { Px4, ArduPilot };

/// How the autopilot files give altitudes: above the take-off point (MAV_FRAME_GLOBAL_RELATIVE_ALT,
/// what QGroundControl uses by default) or above mean sea level (MAV_FRAME_GLOBAL).
enum class AltitudeFrame { RelativeToHome, Amsl };

/// Choices the mission directory does not hold (README "Exporting missions").
struct ExportOptions {
  double margin_m = 0.0;  ///< obstacles grown by this before the leg check [m]
  Firmware firmware = Firmware::Px4;
  /// --vehicle: every UAV's; unset = each UAV's from the mission, fixed-wing where it says none.
  std::optional<planner::VehicleType> vehicle;
  AltitudeFrame altitude_frame = AltitudeFrame::RelativeToHome;
  /// Home (take-off) altitude above mean sea level [m] for every UAV; default: the map's
  /// elevation at each UAV's first waypoint, unknown without a DEM.
  std::optional<double> home_altitude_amsl_m;
};

/// One waypoint of a UAV's simplified path, in the map CRS and in WGS 84, with the altitude
/// the exported mission flies there.
struct ExportWaypoint {
  Eigen::Vector2d xy{0.0, 0.0};            ///< [m, map CRS]
  Eigen::Vector2d lon_lat{0.0, 0.0};       ///< [deg, WGS 84]
  double time_s = 0.0;                     ///< arrival time [s]
  std::optional<double> ground_m;          ///< elevation band at the waypoint [m AMSL]
  std::optional<double> leg_max_ground_m;  ///< highest ground under the leg to the next [m AMSL]
  std::optional<double> leg_min_ground_m;  ///< lowest ground under the leg to the next [m AMSL]
  std::optional<double> altitude_amsl_m;   ///< flown altitude above mean sea level [m]
  std::optional<double> altitude_above_home_m;  ///< flown altitude above the take-off point [m]
};

/// One flight of a UAV, take-off to landing (fleet.return_to_base): waypoints [begin, end) of
/// ExportUav::waypoints. Without return_to_base one flight spans them all.
struct ExportSortie {
  std::size_t begin = 0;
  std::size_t end = 0;
  bool landed = false;  ///< it comes home: the autopilot files land at its last waypoint
};

struct ExportUav {
  int id = 1;
  std::string status;  ///< "Working" or "Faulty"
  int group = 0;       ///< index into ExportMission::groups (0 without groups)
  /// What the autopilot files say: --vehicle, else the mission's, else fixed-wing.
  planner::VehicleType vehicle = planner::VehicleType::FixedWing;
  double speed_mps = 0.0;   ///< cruise speed [m/s] (its group's)
  double altitude_m = 0.0;  ///< planned flight altitude h [m] (its group's)
  std::optional<double> failure_time_s;
  int turns = 0;  ///< direction changes of the simplified path
  int turns_before_simplification = 0;
  double path_length_m = 0.0;
  std::vector<ExportWaypoint> waypoints;  ///< every sortie's, in order
  std::vector<ExportSortie> sorties;      ///< at least one
  /// Smallest distance of the simplified path to an obstacle polygon of the map (unbuffered)
  /// [m]; +infinity when the map has none.
  double min_clearance_m = 0.0;
  std::optional<double> home_amsl_m;  ///< take-off point altitude [m AMSL]; empty = unknown
  /// The plan starts in the air (a re-plan by deroa update: its first waypoint is after t = 0):
  /// no take-off item, and the take-off point is not its first waypoint, so altitudes above
  /// it need --home-alt-m.
  bool airborne_start = false;
  /// Lowest height of the straight legs above the highest ground they cross (elevation band)
  /// [m]; empty without a DEM.
  std::optional<double> min_ground_clearance_m;
  /// Most the straight legs can be above the ground they cross: the higher end of each leg over
  /// its lowest ground [m]; empty without a DEM (or from a mission.json without leg minima).
  std::optional<double> max_height_above_ground_m;
  /// Steepest leg of the flown altitudes [deg from the horizontal, > 0 climbing], its number
  /// within its sortie and that sortie's (1-based); empty with fewer than two waypoints in every
  /// sortie or unknown altitudes.
  std::optional<double> steepest_leg_deg;
  int steepest_leg = 0;
  int steepest_leg_sortie = 1;
  int raised_for_climb = 0;  ///< waypoints flown higher to keep legs within max_climb_deg
};

/// A polygon in WGS 84 (x = longitude, y = latitude) [deg]: closed-free rings, exterior
/// counter-clockwise, holes clockwise (as seen with north up, east right).
struct LonLatPolygon {
  geometry::Ring outer;
  std::vector<geometry::Ring> holes;
};

/// Everything the format writers need, checked and georeferenced.
struct ExportMission {
  std::string source;  ///< the mission directory, for messages
  geometry::GridSpec spec;
  double altitude_m = 0.0;        ///< the planned flight altitude h [m] (of a fleet without groups)
  bool altitude_is_amsl = false;  ///< h above mean sea level (else above the ground below)
  AltitudeFrame altitude_frame = AltitudeFrame::RelativeToHome;  ///< of the autopilot files
  bool home_from_option = false;  ///< take-off altitude given by the user, not the DEM
  double max_climb_deg = 12.0;    /// steepest climb or descent of a leg [deg], 90 = no limit
  double duration_s = 0.0;
  /// fleet.return_to_base: every UAV flies sorties, one autopilot file each.
  bool return_to_base = false;
  std::vector<planner::GroupSummary> groups;  ///< fleet.groups; empty without groups
  std::uint64_t seed = 0;
  /// Unix time [s] of the mission start (mission.start_time); unset = mission times only.
  std::optional<double> start_unix_s;
  std::optional<double> fleet_discovery_probability;  ///< Eq. 9, fleet (metrics.json)
  std::vector<ExportUav> uavs;
  std::vector<geometry::Polygon> obstacles;  ///< the map's obstacle polygons [m, map CRS]
  double margin_m = 0.0;
  std::vector<LonLatPolygon> no_fly;  ///< obstacles buffered by margin_m, in WGS 84
  /// The search area in WGS 84: the bundle's search-area polygons, or the map extent.
  std::vector<LonLatPolygon> search_area;
};

/// A planned mission ready for the format writers (formats.hpp): every simplified leg checked
/// against the obstacles buffered by options.margin_m (CGAL), the flown altitudes fixed — an
/// AMSL mission flies h everywhere; an AGL mission over a DEM flies each waypoint at h above
/// the highest ground of the legs that meet there, so every straight leg stays at least h above
/// the ground it crosses, raised where needed so that no leg is steeper than the scenario's
/// max_climb_deg; an AGL mission without a DEM flies h above the take-off point — and every
/// position converted to WGS 84 (PROJ). h is the UAV's group's; legs join the waypoints of one
/// sortie, none runs from a landing to the next take-off.
/// @throws InputError naming mission.json, the UAV (and sortie) and the leg when a leg crosses a
///         buffered obstacle or passes below the ground, or map.json for a map without CRS.
ExportMission prepareExport(const planner::MissionDocument& doc, const ExportOptions& options);

/// Per-UAV lines for stdout: its group and sorties (where the mission has them), waypoints, legs,
/// the minimum clearance to the nearest obstacle, the heights above the ground crossed and the
/// steepest leg; how the altitudes were chosen.
std::string clearanceSummary(const ExportMission& mission);

}  // namespace deroa::exporter
