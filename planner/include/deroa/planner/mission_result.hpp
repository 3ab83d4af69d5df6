// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deroa/geometry/polygon.hpp"
#include "deroa/geometry/raster.hpp"
#include "deroa/planner/mission_config.hpp"
#include "deroa/planner/visibility.hpp"

namespace deroa::planner {

/// What the CLI hands over after reading a map bundle. All three share prior.spec().
struct PlanningMap {
  geometry::Raster<float> prior;             ///< p ∈ [0, 1], no NaN
  geometry::Raster<std::uint8_t> obstacle;   ///< 1 = cannot be entered, never observed
  std::vector<geometry::Polygon> obstacles;  ///< obstacle polygons, grid CRS [m] (may be empty)
  /// The search area's polygons, grid CRS [m]; empty = the whole map. Cells outside are marked
  /// in `obstacle` too: never entered, never counted.
  std::vector<geometry::Polygon> search_area{};
  /// Ground elevation [m AMSL] per cell (bundle band "elevation"); empty without a DEM.
  geometry::Raster<float> elevation;
  /// The bundle's road_buffer band (Eq. 1, 1 on a road), for road motion of targets; empty when
  /// the bundle has none.
  geometry::Raster<float> road_buffer;
  /// Line of sight at the mission altitude (terrain occlusion); null = every footprint cell is
  /// seen. Used only when MissionConfig::occlusion is set.
  std::shared_ptr<const LineOfSight> line_of_sight;
};

/// One point of a UAV's cell-by-cell track: where it is, its heading on arrival and when.
struct TrackPoint {
  geometry::Cell cell;
  int heading = 0;               ///< 0 = north, clockwise in 45° steps
  double time_s = 0.0;           ///< mission time of arrival [s]
  Eigen::Vector2d xy{0.0, 0.0};  ///< world centre of the cell [m, grid CRS]
  int sortie = 1;                ///< which flight of the UAV (fleet.return_to_base), from 1
  /// Whether the sensor's frame here counts: false on the way home after the mission end.
  bool sensing = true;
};

/// A waypoint of the simplified path (a kept track point or a shortcut end).
struct Waypoint {
  geometry::Cell cell;
  Eigen::Vector2d xy{0.0, 0.0};  ///< [m, grid CRS]
  double time_s = 0.0;           ///< arrival time at this cell along the flown track [s]
  int track_index = 0;           ///< index into UavResult::track
  /// Added along a leg to follow the terrain (followTerrain), not a turn of the track.
  bool terrain_following = false;
  /// Ground under the waypoint: the map's elevation band at its cell [m AMSL]; empty without
  /// a DEM (or a nodata cell).
  std::optional<double> ground_m;
  /// Highest elevation-band value of every cell the straight leg to the next waypoint passes
  /// through (supercover, both ends included) [m AMSL]; empty at the last waypoint or without
  /// a DEM. Lets an exporter keep each leg clear of the ground it crosses.
  std::optional<double> leg_max_ground_m;
  /// Lowest elevation-band value under the same leg [m AMSL] (how high above the ground the leg
  /// may fly).
  std::optional<double> leg_min_ground_m;
};

/// Working: flying (or flew) its mission to the end. Faulty: failed (simulated) or reported
/// lost. Landed: reported landed early.
enum class UavStatus { Working, Faulty, Landed };

/// "Working", "Faulty", "Landed": the names in mission.json and the exports.
inline const char* uavStatusName(UavStatus s) {
  switch (s) {
    case UavStatus::Working:
      return "Working";
    case UavStatus::Faulty:
      return "Faulty";
    case UavStatus::Landed:
      return "Landed";
  }
  return "Working";
}

/// The status a uavStatusName names; nullopt for any other text.
inline std::optional<UavStatus> uavStatusFromName(const std::string& name) {
  for (const UavStatus s : {UavStatus::Working, UavStatus::Faulty, UavStatus::Landed}) {
    if (name == uavStatusName(s)) return s;
  }
  return std::nullopt;
}

/// One flight of a UAV from its take-off cell back to it (fleet.return_to_base).
struct Sortie {
  int first = 0;                    ///< track index of the take-off
  int last = 0;                     ///< track index of the landing (or of the last point flown)
  bool landed = false;              ///< it came home (not lost on the way)
  std::vector<Waypoint> waypoints;  ///< its simplified path
};

struct UavResult {
  int id = 1;     ///< 1-based, as in the paper's figures
  int group = 0;  ///< its fleet.groups entry (0 without groups)
  /// With fleet.return_to_base: its flights in order (their waypoints make up `waypoints`).
  std::vector<Sortie> sorties;
  UavStatus status = UavStatus::Working;
  std::optional<double> failure_time_s;  ///< set when Faulty [s]
  /// Every cell flown, first = the start: the take-off at t = 0, or the last reported state of
  /// a re-planned UAV. Empty for a UAV that does not fly (failed before take-off, or lost or
  /// landed before a re-plan).
  std::vector<TrackPoint> track;
  std::vector<Waypoint> waypoints;  ///< simplified path (start, inflections, end)
  int turns_before = 0;             ///< heading changes along the track
  int turns_after = 0;              ///< direction changes of the simplified path
  double path_length_m = 0.0;       ///< along the track (cell centre to centre) [m]
  /// True when the UAV stopped before the mission end without failing: no feasible step
  /// existed (boxed in by obstacles, the map edge or neighbours).
  bool stopped_early = false;
};

struct TargetResult {
  geometry::Cell cell;
  Eigen::Vector2d xy{0.0, 0.0};
  bool found = false;
  std::optional<double> first_detection_s;
  std::optional<int> found_by;  ///< UAV id of the first true detection
};

/// Wall-clock timing of a run [ms]. Never written to mission.json.
struct Timing {
  int planning_calls = 0;        ///< DE runs (one per UAV per control cycle)
  double cycle_median_ms = 0.0;  ///< per UAV per cycle (DE incl. reward)
  double cycle_max_ms = 0.0;
  double planning_total_ms = 0.0;
  double de_ms = 0.0;          ///< DE bookkeeping (planning minus reward)
  double reward_ms = 0.0;      ///< inside reward evaluations (sampled, see TimedReward)
  double map_update_ms = 0.0;  ///< sensing simulation + Bayes updates
  double mission_ms = 0.0;     ///< whole planMission
  std::int64_t reward_evaluations = 0;
  std::int64_t cache_hits = 0;
};

/// The probability of success of the search so far (POS: Eq. 9 over the looks made up to a
/// time), sampled at the end of every minute of the mission, with its best-cells bound then.
struct PosSample {
  double minute = 0.0;  ///< mission time [min]
  double pos = 0.0;     ///< Eq. 9 over the fleet's looks up to `minute`
  double bound = 0.0;   ///< best-cells prior mass of the cells the swaths could hold by then
};

/// Coverage so far, sampled at the end of every minute as PosSample: Eq. 8 and the
/// high-probability coverage over the looks up to `minute`, each with its swath bound then
/// (the swath cells of the track points flown by then over N_t, and over the high-probability
/// cells).
struct CoverageSample {
  double minute = 0.0;  ///< mission time [min]
  double coverage = 0.0;
  double coverage_bound = 0.0;
  double high_prob_coverage = 0.0;
  double high_prob_bound = 0.0;
};

/// Mission metrics (section 4.1.3 and DESIGN.md). Fractions in [0, 1].
struct Metrics {
  int uav_count = 0;
  int faulty_count = 0;
  int enterable_cells = 0;  ///< N_t of Eq. 8 (non-obstacle cells)
  int high_prob_cells = 0;  ///< enterable cells with prior p > τ
  int covered_cells = 0;    ///< N_c, fleet
  int covered_cells_working = 0;
  double coverage = 0.0;            ///< Eq. 8, fleet: cells ever in a footprint / N_t
  double coverage_working = 0.0;    ///< Eq. 8, UAVs still Working at the end only
  double high_prob_coverage = 0.0;  ///< over prior p > τ cells, fleet (0 if none)
  double high_prob_coverage_working = 0.0;
  double discovery_probability = 0.0;  ///< Eq. 9 = Σ q(c)(1 − (1−P_d)^looks(c)), fleet
  double discovery_probability_working = 0.0;
  double coverage_bound = 0.0;  ///< swath-limited bound on `coverage`
  double coverage_bound_working = 0.0;
  double discovery_bound = 0.0;  ///< best-cells prior-mass bound on Eq. 9
  /// One per minute; the last is Eq. 9 at the end. With moving targets: the cumulative
  /// detection probability P(t) of the moving target instead, bounded by Σ over frames of
  /// P_d × the unsearched predicted mass of the frame's best max|footprint| cells.
  std::vector<PosSample> pos_over_time;
  /// One per minute as pos_over_time; the last is `coverage` and `high_prob_coverage`.
  std::vector<CoverageSample> coverage_over_time;
  bool targets_move = false;  ///< targets.motion is not static
  /// P(T) = 1 − Π_k (1 − P(frame k detects | no detection before)) over every frame in time
  /// order, one target located by the normalized prior and moving by targets.motion between
  /// frames (= Eq. 9 for static targets).
  double cumulative_detection_probability = 0.0;
  /// E[min(T_d, T)] = ∫_0^T (1 − P(t)) dt: the expected time to detection, counting a target
  /// not found by the mission end as found at T [s] (≤ T; T when P(T) = 0).
  double expected_time_to_detection_s = 0.0;
  /// Share of the one target's prior mass carried off the map by the motion by T (unsearched).
  double escaped_mass = 0.0;
  /// Finding early: each newly detected mass × γ^(fleet distance flown by then, km)
  /// (DetectionOverTime::discounted_probability), ≤ P(T), with its bound.
  double discounted_detection = 0.0;
  double discounted_detection_bound = 0.0;
  double swath_area_ratio = 0.0;  ///< N·(πab + 2b·v·T)/area_enterable, continuous form
  /// Reach bound on `coverage`: the share of enterable cells within (path flown + footprint
  /// reach) of some UAV's start — what the fleet could see at all from where it took off. Far
  /// below the swath bound when a short mission starts from one base.
  double reach_bound = 0.0;
  int targets_total = 0;
  int targets_found = 0;
  int true_detections = 0;
  int false_alarms = 0;
  int turns_before = 0;  ///< fleet totals
  int turns_after = 0;
  double path_length_m = 0.0;  ///< fleet total [m]
  /// Terrain occlusion: true when only cells in line of sight were observed (a terrain model
  /// and sensor.occlusion); coverage and Eq. 9 then count visible cells only.
  bool occlusion_modelled = false;
  std::int64_t hidden_frame_cells = 0;  ///< footprint cells hidden by terrain, over all frames
  std::int64_t frame_cells = 0;         ///< enterable footprint cells over all frames
  std::int64_t visibility_rays = 0;     ///< line-of-sight queries answered by ray casting
  Timing timing;
};

/// One plan the default planner `auto` compared (portfolio.hpp).
struct PortfolioCandidate {
  std::string kind;          ///< its planner.kind
  double probability = 0.0;  ///< P(T), Metrics::cumulative_detection_probability
  double discounted = 0.0;   ///< D, Metrics::discounted_detection
  double score = 0.0;        ///< portfolioScore: (P + D) / 2
  double mission_ms = 0.0;   ///< its planning time [ms]
};

/// Everything a plan run produces.
struct MissionResult {
  MissionConfig config;
  geometry::GridSpec spec;
  double duration_s = 0.0;                 ///< T [s]
  FootprintShape footprint;                ///< the first group's (the fleet's without groups)
  std::vector<FootprintShape> footprints;  ///< per group (MissionSetup::footprints)
  std::vector<UavResult> uavs;
  geometry::Raster<float> posterior;     ///< the map after all Bayes updates
  geometry::Raster<std::int32_t> looks;  ///< observations per cell
  std::vector<TargetResult> targets;     ///< ground truth of the simulation
  /// Per minute k of the mission (times in (60k, 60(k+1)] s, t = 0 in minute 0): the Eq. 9
  /// gain of its looks, Σ p·P_d·(1 − P_d)^n over them (prior p, n earlier looks of the cell).
  std::vector<double> pos_gain_per_minute;
  Metrics metrics;
  /// planner.kind auto: every candidate in portfolioKinds' order, and the one flown (its
  /// index); empty for a single planner.
  std::vector<PortfolioCandidate> portfolio{};
  int portfolio_choice = -1;
};

}  // namespace deroa::planner
