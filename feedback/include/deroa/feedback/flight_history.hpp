// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "deroa/feedback/flight_log.hpp"
#include "deroa/geometry/raster.hpp"
#include "deroa/planner/kinematics.hpp"
#include "deroa/planner/mission_result.hpp"
#include "deroa/planner/mission_setup.hpp"
#include "deroa/planner/sensor.hpp"
#include "deroa/planner/visibility.hpp"
#include "deroa/planner/world_model.hpp"

namespace deroa::feedback {

/// One sensor frame of a flown track: the UAV entered `pose.cell` at `pose.time_s`, flying
/// along `pose.heading` (its course snapped to the nearest of the 8 grid headings).
struct FlownFrame {
  planner::Pose pose;
  Eigen::Vector2d xy{0.0, 0.0};  ///< where the track entered the cell [m, map CRS]
};

/// The frames of a track: one at its first vertex, then one each time the track enters another
/// cell, found by walking every segment in sub-steps of at most a third of a cell (an odd count,
/// so a diagonal from centre to centre never samples the corner between two side cells). For a
/// track through cell centres, as `deroa plan` flies them, these are exactly its track points.
/// Vertices off the map give no frame. `first_heading` is used when the track never moves;
/// `already_in`, the cell the UAV's previous log ended in, gives no new frame until the track
/// leaves it (one log split in two looks as often as the whole).
std::vector<FlownFrame> flownFrames(const FlownTrack& track, const geometry::GridSpec& spec,
                                    int first_heading,
                                    std::optional<geometry::Cell> already_in = std::nullopt);

/// The search so far: the map after every flown look and report, and where each UAV is.
struct SearchState {
  geometry::Raster<float> belief;        ///< target-existence probability per cell
  geometry::Raster<std::int32_t> looks;  ///< flown looks per cell, over all updates
  std::vector<planner::UavStart> uavs;   ///< per UAV (index = id − 1)
  /// Per UAV: the time of its last look in the map; none before its first. Frames up to it are
  /// in the map already and are not applied again when a later log repeats them.
  std::vector<std::optional<double>> looked_until_s;
  double now_s = 0.0;           ///< time of the latest update; 0 before the first [s]
  std::vector<Report> reports;  ///< every report applied so far (for duplicates)
};

/// The state before anything was flown: the prior, and each UAV at the start of its planned
/// track (a UAV without a track as `status`, e.g. failed before take-off).
SearchState initialState(const geometry::Raster<float>& prior,
                         const std::vector<planner::UavResult>& planned);

/// What one update did.
struct UpdateSummary {
  double now_s = 0.0;
  std::vector<FlownTrack> tracks;    ///< per UAV, merged, in time order: what was read
  std::vector<Report> reports;       ///< applied, in time order (duplicates left out)
  int frames = 0;                    ///< sensor frames replayed
  std::int64_t looks = 0;            ///< cell observations of those frames
  std::int64_t hidden = 0;           ///< footprint cells hidden by terrain in those frames
  std::vector<int> assumed_on_plan;  ///< UAVs without a flown track, flown on their plan
  std::vector<std::string> warnings;
  double mass_before = 0.0;  ///< Σ p over enterable cells before the update
  double mass_after = 0.0;
  /// Enterable cells looked at by the flights so far (all updates), and all enterable cells:
  /// their ratio is the flown grid coverage, Eq. 8 over the flown looks.
  int covered_cells = 0;
  int enterable_cells = 0;
};

/// What an update needs to know of the mission and the map.
struct UpdateContext {
  const planner::WorldModel* map = nullptr;  ///< obstacles and grid (its probabilities unused)
  const std::vector<geometry::Polygon>* no_fly = nullptr;  ///< the bundle's obstacle polygons
  /// Per UAV (index id − 1): its vehicle's footprint tables (its group's in a mixed fleet).
  std::vector<const planner::FootprintTables*> footprints;
  const planner::VisibilityCache* visibility = nullptr;  ///< terrain occlusion; null = none
  planner::DetectionModel detection;                     ///< the fleet's sensor
  double duration_s = 0.0;                               ///< mission time T [s]
  /// The tracks the UAVs were planned to fly from the state (the previous mission folder).
  const std::vector<planner::UavResult>* planned = nullptr;
  /// How the targets move (null: static): the map is predicted through the time steps between
  /// the looks and reports, and up to `now`, so it always stands at the step of state.now_s.
  const planner::TargetMotion* motion = nullptr;
};

/// Applies flown tracks and reports to `state` (README "The search loop"), in time order:
/// - every frame of a track after the UAV's looked_until_s (earlier ones are in the map) is a
///   look of every footprint cell in line of sight with no detection: Eq. 3 with the fleet's P_d
///   — except the cells the same UAV reports a detection or clue in at that frame (the report is
///   that look's outcome);
/// - a detection or clue with confidence c moves each cell it names (the point's cell, the
///   cells within radius_m or with their centre in the area, else the area's centroid cell) to
///   c·P(H|D) + (1 − c)·p: Eq. 3 with "detected" for a report that is genuine with probability c
///   and void otherwise; searched areas do the same with "not detected" and the report's p_d;
///   lost / landed end the UAV's flight (the earliest report stands);
/// - a working UAV's new state is its last flown vertex (heading: that of its last cell entry);
///   one without a flown track is taken to have flown its plan up to now or its reported end (a
///   warning), and is re-planned from there.
/// `now_s` (default: the latest time read, at least state.now_s) must not precede state.now_s.
/// @throws InputError naming the input (`source` of the track or report, or "--now"): a UAV the
///         mission does not have, a vertex off the map, times after now or after the mission
///         end, a report outside the map. Warnings (in the summary): a track entering a no-fly
///         zone (UAV, time, zone), the same event twice, a report an earlier update applied,
///         vertices already in the map, a track after its UAV was reported lost or landed.
UpdateSummary applyUpdate(SearchState& state, const UpdateContext& context,
                          std::vector<FlownTrack> tracks, std::vector<Report> reports,
                          std::optional<double> now_s, int uav_count);

}  // namespace deroa::feedback
