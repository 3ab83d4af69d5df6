// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deroa/geometry/grid_spec.hpp"
#include "deroa/planner/allocation.hpp"
#include "deroa/planner/de_optimizer.hpp"
#include "deroa/planner/sensor.hpp"
#include "deroa/planner/target_motion.hpp"
#include "deroa/planner/world_model.hpp"

namespace deroa::planner {

struct PlanningMap;

/// Reward weights of Eq. 6–7 (S1 is the hard constraint and multiplies the sum).
struct RewardWeights {
  double beta2 = 0.2;  ///< S2, communication
  double beta3 = 0.3;  ///< S3, energy (turns), Eq. 4
  double beta4 = 0.5;  ///< S4, high-probability coverage, Eq. 5
};

enum class FaultMode { None, Scheduled, Random };

/// Reference of fleet.altitude_m: above ground level under the UAV, or above mean sea level.
enum class AltitudeReference { Agl, Amsl };

/// PSO settings (planner.pso). Defaults: Clerc–Kennedy constriction (w = 0.7298,
/// c1 = c2 = 1.49618), a standard choice, not tuned on any experiment.
struct PsoParams {
  double inertia = 0.7298;     ///< w
  double cognitive = 1.49618;  ///< c1, pull towards the particle's best
  double social = 1.49618;     ///< c2, pull towards the swarm's best
};

/// What a plan's steps are scored by (planner.objective): the paper's S1–S4 reward (Eq. 4–7), or
/// the detection probability the plan adds over its horizon on the predicted belief (pos); auto
/// is pos when targets move (targets.motion), the reward otherwise.
enum class Objective { Auto, Reward, Pos };

/// mission.yaml `planner.pattern:` — the IAMSAR search patterns' parameters (kinds
/// expanding-square, sector, creeping-line, rings; planner/README.md, "Search patterns"). Unset
/// keys take the pattern's defaults there.
struct PatternSettings {
  std::optional<Eigen::Vector2d> datum_xy;       ///< [m, map CRS]; unset: the prior's centroid
  std::optional<Eigen::Vector2d> datum_lat_lon;  ///< [deg, WGS 84] latitude, longitude
  /// Track spacing S [m]; unset: S = W / C, W the sweep width (swath 2·semi-minor, ≥ 1 cell).
  std::optional<double> spacing_m;
  double coverage_factor = 1.0;  ///< C = W / S (IAMSAR); > 1 closer tracks, < 1 wider
  /// Bearing of the first leg [deg, 0 = north, clockwise]; creeping line: of its legs
  /// (unset: along the longer side of the area), others: unset = 0.
  std::optional<double> orientation_deg;
  std::optional<double> radius_m;  ///< sector search radius R [m]; unset: 5·S
};

/// mission.yaml `planner:` — the per-UAV optimizer inside the shared DMPC loop and its settings
/// (planner/README.md, "Planners").
struct PlannerSettings {
  std::string kind = "auto";  ///< planner.kind: a name of plannerRegistry()
  int horizon = 8;            ///< L, steps per plan (individual dimension)
  int steps_per_cycle = 1;    ///< steps executed before re-planning
  /// DE population, generations, F, CR, reset rate; PSO takes its swarm size and iterations
  /// from the population and generations, so both make the same fitness calls.
  DeParams de;
  PsoParams pso;                                 ///< planner.pso (kind pso only)
  AllocationSettings allocation;                 ///< planner.allocation (cooperative kinds)
  RewardWeights weights_inside{0.2, 0.3, 0.5};   ///< UAV in a cell with prior p > τ (Eq. 6)
  RewardWeights weights_outside{0.2, 0.1, 0.7};  ///< otherwise (Eq. 7)
  Objective objective = Objective::Auto;
  PatternSettings pattern;  ///< planner.pattern (the search-pattern kinds)
};

/// "UAV `uav` fails at `time_s`" (UAV ids are 1-based, as in the paper's figures).
struct ScheduledFault {
  int uav = 1;
  double time_s = 0.0;  ///< [s] from mission start
};

/// Resource limits of a run (mission.yaml `limits:`, like region.yaml's `limits:`).
struct PlanningLimits {
  /// Missions whose estimated planner memory exceeds this are refused before planning [GB]
  /// (memory_budget.hpp).
  double max_memory_gb = 4.0;
};

/// targets.last_known: where and how long before the mission start the target was last seen.
struct LastKnownPosition {
  std::optional<Eigen::Vector2d> xy;       ///< [m, map CRS]
  std::optional<Eigen::Vector2d> lat_lon;  ///< [deg, WGS 84]
  double before_start_s = 0.0;             ///< time from the sighting to t = 0 [s]
};

/// The kind of aircraft: how it takes off, lands and turns (exports), nothing else.
enum class VehicleType { Multirotor, FixedWing };

/// "multirotor", "fixed-wing": the names in mission.yaml, mission.json and the exports.
inline const char* vehicleTypeName(VehicleType t) {
  return t == VehicleType::FixedWing ? "fixed-wing" : "multirotor";
}

/// One group of identical vehicles of a mixed fleet (fleet.groups). A key a group does not give
/// keeps the fleet's (fleet: and sensor:) value.
struct VehicleGroup {
  std::string name;  ///< default "group <k>" (1-based)
  int count = 1;
  VehicleType vehicle = VehicleType::Multirotor;
  double speed_mps = 80.0 / 3.6;
  double altitude_m = 5000.0;
  TurnSet turns;
  double endurance_s = 5.0 * 3600.0;
  double reserve_s = 0.0;
  double turnaround_s = 600.0;
  std::optional<double> sensor_radius_m;
  double half_angle_deg = 45.0;
  double tilt_deg = 0.0;
  /// Where the group takes off [m, grid CRS]; empty = the fleet's bases.
  std::vector<Eigen::Vector2d> bases;
  /// The group's planner (fleet.groups[i].planner, a name of plannerRegistry()); unset = the
  /// mission's planner.kind.
  std::optional<std::string> planner;
};

/// Everything in mission.yaml, in SI units. Defaults follow the paper (section 4.1.2).
/// The YAML schema and its units are listed in planner/README.md.
struct MissionConfig {
  // --- fleet ---
  int uav_count = 10;
  std::vector<geometry::Cell> starts;  ///< explicit start cells; empty → spread from base
  /// Bases the UAVs take off from, UAV i from base i mod their number [m, grid CRS]
  /// (fleet.base_xy for one, fleet.bases for several); none → spread_bases, or the map centre.
  std::vector<Eigen::Vector2d> bases;
  /// fleet.bases: N — N bases at the centres of a near-square grid of N parts of the map.
  int spread_bases = 0;
  int start_heading = 0;          ///< 0 = north, clockwise in 45° steps (0..7)
  double speed_mps = 80.0 / 3.6;  ///< cruise speed [m/s] (80 km/h)
  double altitude_m = 5000.0;     ///< flight altitude h [m]
  /// The turns of one step (fleet.max_turn_deg; default ±45°, the paper).
  TurnSet turns;
  /// What a step's duration follows (fleet.step_time).
  StepTime step_time = StepTime::Distance;
  /// What altitude_m is measured from: the ground under the UAV (Agl) or sea level (Amsl).
  /// Matters with an elevation band or terrain model: occlusion, terrain clearance, exported
  /// altitudes and, for AMSL, the footprint height (mean height above the ground).
  AltitudeReference altitude_reference = AltitudeReference::Agl;
  double terrain_margin_m = 100.0;  ///< warn when the UAV comes this close to terrain [m]
  /// AGL missions over a DEM: extra height above the ground the exported legs may fly
  /// (followTerrain); unset → altitude_m / 5, 0 → legs as planned (no waypoints added).
  std::optional<double> terrain_following_m;
  /// Steepest climb or descent the vehicle flies [deg from the horizontal]: the export raises
  /// waypoints so that no leg between them is steeper (90 = no limit).
  double max_climb_deg = 12.0;
  double endurance_s = 5.0 * 3600.0;  ///< maximum flight time [s] (5 h)
  /// fleet.vehicle; unset = not stated (the exports then use their --vehicle)
  std::optional<VehicleType> vehicle;
  /// fleet.return_to_base: every UAV keeps the time to fly back to its take-off cell (around
  /// obstacles) within its endurance minus the reserve, lands there at the end, and flies
  /// further sorties after a turnaround while the mission lasts. false: the plan ends where
  /// the mission time runs out (the paper's missions).
  bool return_to_base = false;
  double reserve_s = 0.0;       ///< fleet.reserve_min: flight time kept back on landing [s]
  double turnaround_s = 600.0;  ///< fleet.turnaround_min: on the ground between sorties [s]
  /// fleet.groups: a mixed fleet, UAVs numbered group by group; empty = one group, the fleet
  /// above. groupConfig gives a group's vehicles as a config of their own.
  std::vector<VehicleGroup> groups;
  // --- sensor ---
  std::optional<double> sensor_radius_m;  ///< given directly: circular footprint R [m]
  double half_angle_deg = 45.0;           ///< θ; R = h·tan θ = 5 km with the defaults
  double tilt_deg = 0.0;                  ///< α; semi-major h·tan(θ + |α|)
  DetectionModel detection;               ///< P_d = 0.9, P_fa = 0.05
  /// With a terrain model in the bundle, only footprint cells in line of sight are observed.
  bool occlusion = true;
  // --- mission ---
  std::optional<double> duration_s = 150.0 * 60.0;  ///< mission time T [s]
  std::optional<int> duration_steps;  ///< or T in straight-step times (cell_size/speed)
  double separation_m = 2000.0;       ///< d_1, minimum distance between UAVs [m]
  double comm_range_m = 50000.0;      ///< d_2 (d_c), communication range [m]
  /// How looks are reported. false (operational plans): every look is a non-detection (the
  /// expected observation model of a search plan before anything is found), no targets, no
  /// random reports. true: the Monte-Carlo ground truth of section 4 (target_count targets
  /// drawn from the prior, reports drawn with P_d / P_fa), which the experiments use.
  bool simulate = false;
  /// mission.start_time: when t = 0 is (ISO 8601 with a zone), so that flight logs with
  /// absolute times (GPX) can be read and exports carry them; empty = mission times only.
  std::optional<std::string> start_time;
  int target_count = 10;                    ///< M simulated ground-truth targets (simulate)
  double high_probability_threshold = 0.6;  ///< τ: "high-probability" cells have p > τ
  /// γ of the time-discounted detection score: mass found after the fleet has flown D km in all
  /// counts γ^D (mission.discount_per_km, in (0, 1]).
  double discount_per_km = 0.95;
  /// targets.motion: how targets move between looks (static by default).
  MotionConfig motion;
  /// targets.last_known: the belief at t = 0 is this sighting moved by `motion` since
  /// (applyLastKnown), instead of the map's prior.
  std::optional<LastKnownPosition> last_known;
  PlannerSettings planner;
  // --- faults ---
  FaultMode fault_mode = FaultMode::None;
  std::vector<ScheduledFault> scheduled_faults;
  double fault_rate_per_hour = 0.0;  ///< per UAV, exponential failure times
  // --- simulation ---
  std::uint64_t seed = 1;
  PlanningLimits limits;
  /// Where the config was read from (the mission.yaml path, for messages); empty when built in
  /// code.
  std::string source;
};

/// Reads mission.yaml strictly: an unknown key, a wrong type or a value out of range throws
/// InputError "<file>:<line>:<col>: key '<section.key>' …". A missing file throws InputError
/// naming it. Checks across keys (d_1 < d_2, …) and against the map are setUpMission's.
MissionConfig loadMissionConfig(const std::filesystem::path& yaml);

/// The same from YAML text; `source` names it in messages.
MissionConfig parseMissionConfig(const std::string& yaml_text, const std::string& source);

/// The map-independent checks of setUpMission (ranges, d_1 < d_2, duration ≤ endurance when
/// given in minutes, scheduled faults naming existing UAVs, the optimizer population within
/// limits.max_memory_gb). Throws InputError naming the key and `source`.
void validateConfig(const MissionConfig& config, const std::string& source);

/// The footprint shape of the config's sensor, with h = fleet.altitude_m (AGL missions, and
/// AMSL missions without an elevation band: the ground is then taken at sea level).
FootprintShape footprintShape(const MissionConfig& config);

/// The ground under the enterable (non-obstacle) cells that have elevation data.
struct EnterableGround {
  double mean_m = 0.0;     ///< mean ground elevation [m AMSL]
  double highest_m = 0.0;  ///< highest ground elevation [m AMSL]
  geometry::Cell highest_cell;
  int cells = 0;  ///< enterable cells with data
};

/// Ground statistics from map.elevation (NaN = no data); nullopt without an elevation band of
/// the map's size or without data on any enterable cell.
std::optional<EnterableGround> enterableGround(const PlanningMap& map);

/// The footprint shape on `map`. An AMSL mission over an elevation band uses one constant
/// height for the whole mission: h = altitude_m − mean ground of the enterable cells with data
/// (the mean height above the ground; setUpMission guarantees altitude_m clears the highest
/// ground). Otherwise as footprintShape(config).
FootprintShape footprintShape(const MissionConfig& config, const PlanningMap& map);

/// The terrain-following tolerance of the exported legs [m]: fleet.terrain_following_m, by
/// default altitude_m / 5; 0 for AMSL missions (they fly level).
double terrainFollowingM(const MissionConfig& config);

/// Mission time T [s] on a grid (duration_steps needs the cell size).
double missionDurationS(const MissionConfig& config, const geometry::GridSpec& spec);

/// The objective a mission plans with (planner.objective, auto resolved).
inline Objective planningObjective(const MissionConfig& config) {
  if (config.planner.objective != Objective::Auto) return config.planner.objective;
  return config.motion.isStatic() ? Objective::Reward : Objective::Pos;
}

/// How many groups the fleet has (1 without fleet.groups).
inline int groupCount(const MissionConfig& config) {
  return config.groups.empty() ? 1 : static_cast<int>(config.groups.size());
}

/// The group of UAV `index` (0-based): groups take the ids in order.
int groupOfUav(const MissionConfig& config, int index);

/// The config of group `group`'s vehicles: the fleet and sensor fields replaced by the group's
/// (speed, altitude, turns, endurance, reserve, turnaround, sensor, bases, vehicle, and
/// planner.kind when the group names a planner), the groups list kept; uav_count stays the
/// whole fleet's. Without groups, the config.
MissionConfig groupConfig(const MissionConfig& config, int group);

/// Straight-step time cell_size / speed [s].
inline double straightStepS(const MissionConfig& config, const geometry::GridSpec& spec) {
  return spec.cell_size / config.speed_mps;
}

/// How long the mission's steps take on a grid of `spec`.
inline StepTiming stepTiming(const MissionConfig& config, const geometry::GridSpec& spec) {
  return {spec.cell_size, config.speed_mps, config.step_time};
}

}  // namespace deroa::planner
